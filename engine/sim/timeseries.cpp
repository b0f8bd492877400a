#include "engine/sim/timeseries.h"

#include <cmath>
#include <iomanip>
#include <limits>

namespace jumpsweep {

const std::vector<std::string>& TimeSeriesColumns() {
  static const std::vector<std::string> cols = {
      "t_s", "x_m", "z_m", "alpha_foot_rad", "q_hip_rad", "q_knee_rad", "q_ankle_rad",
      "vx_mps", "vz_mps", "alphad_foot_radps", "qd_hip_radps", "qd_knee_radps", "qd_ankle_radps",
      "tau_hip_Nm", "tau_knee_Nm", "tau_ankle_Nm",
      "f_heel_n_N", "f_heel_t_N", "f_toe_n_N", "f_toe_t_N", "gap_heel_m", "gap_toe_m",
      "spring_length_m", "spring_tension_N", "spring_engaged",
      "com_x_m", "com_z_m", "com_vx_mps", "com_vz_mps", "angmom_com_kgm2ps",
      "power_hip_W", "power_knee_W", "power_ankle_W", "vn_heel_mps", "vn_toe_mps"};
  return cols;
}

std::vector<std::vector<double>> TimeSeriesRows(const Trajectory<double>& tr) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n_states = tr.ok ? tr.num_steps + 1 : std::max(tr.failed_step, 0) + 1;
  std::vector<std::vector<double>> rows;
  rows.reserve(n_states);
  for (int k = 0; k < n_states; ++k) {
    const bool step = k < tr.num_steps && (tr.ok || k < tr.failed_step);
    std::vector<double> r;
    r.reserve(TimeSeriesColumns().size());
    r.push_back(k * tr.dt_s);
    for (int i = 0; i < 6; ++i) r.push_back(tr.q[k](i));
    for (int i = 0; i < 6; ++i) r.push_back(tr.v[k](i));
    for (int i = 0; i < 3; ++i) r.push_back(step ? tr.tau[k](i) : nan);
    for (int i = 0; i < 4; ++i) r.push_back(step ? tr.impulse[k](i) / tr.dt_s : nan);
    r.push_back(tr.gap[k](0));
    r.push_back(tr.gap[k](1));
    r.push_back(step ? tr.spring_length[k] : nan);
    r.push_back(step ? tr.spring_tension[k] : nan);
    r.push_back(step ? static_cast<double>(tr.spring_engaged[k]) : nan);
    r.push_back(tr.com[k](0));
    r.push_back(tr.com[k](1));
    r.push_back(tr.com_vel[k](0));
    r.push_back(tr.com_vel[k](1));
    r.push_back(tr.angmom[k]);
    for (int i = 0; i < 3; ++i) r.push_back(step ? tr.power[k](i) : nan);
    r.push_back(tr.contact_vel[k](0));
    r.push_back(tr.contact_vel[k](1));
    rows.push_back(std::move(r));
  }
  return rows;
}

void WriteTimeSeriesCsv(std::ostream& os, const std::vector<std::vector<double>>& rows) {
  const auto& cols = TimeSeriesColumns();
  for (size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << "\n" << std::setprecision(10);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      if (i) os << ",";
      if (!std::isnan(r[i])) os << r[i];
    }
    os << "\n";
  }
}

}  // namespace jumpsweep
