// Time stepping: statics, flight, stance momentum, contact, springs, Jets.
#include <doctest/doctest.h>

#include <random>

#include "engine/contact/stewart_trinkle.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/run_motion.h"
#include "engine/sim/simulate_jet.h"
#include "engine/sim/summary.h"

using namespace jumpsweep;

namespace {

RunSpec Spec(const std::string& robot = "biarticular", double dt = 0.005) {
  return ResolveRunSpec({{"robot", robot}, {"dt", dt}});
}

std::vector<double> Guess(const RunSpec& s, InitialGuess g) {
  return MakeInitialGuess(g, s.sim.layout, s.sim.q_start, s.sim.q_final);
}

std::vector<double> Hold(const RunSpec& s) {
  std::vector<double> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < s.sim.layout.num_free; ++i) x.push_back(s.sim.q_start[j]);
  return x;
}

// Free points at q_start; with q_final = q_start too, the joints never move.
std::vector<double> Hold(RunSpec* s) {
  s->sim.q_final = s->sim.q_start;
  const RunSpec& spec = *s;
  return Hold(spec);
}

// The jumping motions the contact checks run over.
std::vector<std::vector<double>> Motions(const RunSpec& s) {
  std::vector<std::vector<double>> m;
  for (int i = 0; i < 6; ++i) m.push_back(MakeStart(i, 42, 0.3, s.sim.layout, s.sim.q_start, s.sim.q_final));
  return m;
}

}  // namespace

TEST_CASE("holding the squat is static equilibrium with MODEL.md §4's forces and torques") {
  RunSpec s = Spec("conventional");
  const auto tr = SimulateMotion(s, Hold(&s));
  REQUIRE(tr.ok);
  const double h = s.sim.dt_s;
  for (int k = 0; k < tr.num_steps; ++k) {
    CHECK(tr.impulse[k](0) / h == doctest::Approx(5.70).epsilon(0.002));
    CHECK(tr.impulse[k](2) / h == doctest::Approx(37.72).epsilon(0.001));
    // No net friction (up to the Delassus regularization's 1e-5 N).
    CHECK(std::abs(tr.impulse[k](1) + tr.impulse[k](3)) / h < 1e-3);
    CHECK(tr.tau[k](0) == doctest::Approx(-2.37).epsilon(0.005));
    CHECK(tr.tau[k](1) == doctest::Approx(3.59).epsilon(0.005));
    CHECK(tr.tau[k](2) == doctest::Approx(-3.20).epsilon(0.005));
  }
  CHECK((tr.q.back().head<3>() - tr.q.front().head<3>()).norm() < 1e-6);
}

TEST_CASE("dropped from 0.5 m with joints held, the COM falls at g") {
  RunSpec s = Spec("conventional");
  s.sim.initial_lift_m = 0.5;
  const auto tr = SimulateMotion(s, Hold(&s));
  REQUIRE(tr.ok);
  const double h = s.sim.dt_s;
  int flight_steps = 0;
  for (int k = 0; k + 1 < tr.num_steps; ++k) {
    if (tr.impulse[k](0) != 0.0 || tr.impulse[k](2) != 0.0) break;
    const Vec2<double> a = (tr.com_vel[k + 1] - tr.com_vel[k]) / h;
    CHECK(std::abs(a(0)) < 1e-9);
    CHECK(a(1) == doctest::Approx(-9.81).epsilon(1e-9));
    ++flight_steps;
  }
  // Free fall of 0.5 m takes 0.319 s = 63 steps.
  CHECK(flight_steps >= 62);
  CHECK(flight_steps <= 65);
  // It lands: a normal impulse follows, and the penetration stays small.
  CHECK(Summarize(s, s.Model(), tr).feasibility.max_penetration_m < 0.02);
}

TEST_CASE("in flight with joints moving: angular momentum about the COM is constant, COM at g") {
  // Thrown clear of the ground, the leg runs its hold-extend motion in the air.
  double drift[2], acc_err[2];
  for (int pass = 0; pass < 2; ++pass) {
    RunSpec s = Spec("conventional", pass == 0 ? 0.005 : 0.0025);
    s.sim.initial_lift_m = 2.0;
    s.sim.initial_vz_mps = 3.0;
    const auto tr = SimulateMotion(s, Guess(s, InitialGuess::kLinear));
    REQUIRE(tr.ok);
    double max_drift = 0, sum_acc = 0;
    for (int k = 0; k <= tr.num_steps; ++k) {
      REQUIRE(tr.gap[k].minCoeff() > 0.1);
      max_drift = std::max(max_drift, std::abs(tr.angmom[k] - tr.angmom[0]));
    }
    for (int k = 0; k < tr.num_steps; ++k) {
      CHECK(tr.impulse[k].norm() == 0.0);
      sum_acc += (tr.com_vel[k + 1](1) - tr.com_vel[k](1)) / s.sim.dt_s + 9.81;
    }
    drift[pass] = max_drift;
    acc_err[pass] = std::abs(sum_acc / tr.num_steps);
    MESSAGE("h = " << s.sim.dt_s << ": max |H - H0| = " << max_drift
                   << " kg m^2/s, mean COM acc error = " << acc_err[pass] << " m/s^2");
  }
  // First order: small, and halving with h (a deviation that does not shrink is a bug).
  CHECK(drift[0] < 0.01);
  CHECK(drift[1] / drift[0] == doctest::Approx(0.5).epsilon(0.3));
  CHECK(acc_err[0] < 0.05 * 9.81);
  CHECK(acc_err[1] < 0.7 * acc_err[0] + 1e-9);
}

TEST_CASE("in stance, the contact impulses equal m dv_com + m g h") {
  // Summed over the stance, per motion; the scheme is first order, so the
  // relative error is a few percent at h = 5 ms and halves with h.
  const RunSpec base = Spec("conventional");
  for (const auto& free : Motions(base)) {
    double rel[2];
    for (int pass = 0; pass < 2; ++pass) {
      const RunSpec s = Spec("conventional", pass == 0 ? 0.005 : 0.0025);
      const double m = s.Model().TotalMass(), h = s.sim.dt_s;
      const auto tr = SimulateMotion(s, free);
      REQUIRE(tr.ok);
      Vec2<double> sum_p = Vec2<double>::Zero(), sum_rhs = Vec2<double>::Zero();
      for (int k = 0; k < tr.num_steps; ++k) {
        if (tr.impulse[k](0) + tr.impulse[k](2) == 0.0) continue;
        const Vec2<double> p(tr.impulse[k](1) + tr.impulse[k](3), tr.impulse[k](0) + tr.impulse[k](2));
        sum_p += p;
        sum_rhs += m * (tr.com_vel[k + 1] - tr.com_vel[k]) + Vec2<double>(0, m * 9.81 * h);
      }
      rel[pass] = (sum_p - sum_rhs).norm() / sum_p.norm();
    }
    MESSAGE("stance momentum error: " << rel[0] << " at h = 5 ms, " << rel[1] << " at 2.5 ms");
    CHECK(rel[0] < 0.05);
    CHECK(rel[1] < 0.7 * rel[0] + 1e-4);
  }
}

TEST_CASE("friction cone and complementarity hold at every step") {
  for (const char* robot : {"conventional", "monoarticular", "biarticular"}) {
    const RunSpec s = Spec(robot);
    const double mu = s.sim.friction;
    for (const auto& free : Motions(s)) {
      const auto tr = SimulateMotion(s, free);
      REQUIRE(tr.ok);
      for (int k = 0; k < tr.num_steps; ++k) {
        for (int c = 0; c < 2; ++c) {
          const double pn = tr.impulse[k](2 * c), pt = tr.impulse[k](2 * c + 1);
          CHECK(pn >= -1e-12);
          CHECK(std::abs(pt) <= mu * pn + 1e-9);
          // A normal impulse only where the point ends the step on the ground.
          if (pn > 1e-9) CHECK(std::abs(tr.gap[k + 1](c)) < 2e-4);
        }
      }
      CHECK(Summarize(s, s.Model(), tr).feasibility.max_penetration_m < 0.002);
    }
  }
}

TEST_CASE("a block on a slope sticks below the friction angle and slides above it") {
  // Two contacts (corners) of a translating block of mass m on a slope of
  // angle theta: J maps (v_t, v_n) to (n1, n2, t1, t2); D = J J^T / m (rank 2).
  const double m = 2.0, g = 9.81, h = 0.01, mu = 0.5;
  for (double theta_deg : {10.0, 20.0, 25.0, 35.0, 45.0}) {
    const double th = theta_deg * M_PI / 180;
    Eigen::Matrix<double, 4, 2> J;
    J << 0, 1, 0, 1, 1, 0, 1, 0;
    const Eigen::Matrix4d D = J * J.transpose() / m;
    const Eigen::Vector2d v_free(-g * std::sin(th) * h, -g * std::cos(th) * h);  // (t, n)
    const Vec4<double> c = J * v_free;
    const auto sol = contact::SolveContactLcp<double>(D, c, Vec2<double>::Zero(), h, mu, 1e-9, {});
    REQUIRE(sol.info.status == contact::LcpStatus::kSolved);
    const Eigen::Vector2d v = v_free + J.transpose() * sol.impulse / m;
    CHECK(std::abs(v(1)) < 1e-6);  // stays on the slope
    if (std::tan(th) < mu) {
      CHECK(std::abs(v(0)) < 1e-6);  // sticks
    } else {
      const double a = -(g * std::sin(th) - mu * g * std::cos(th));
      CHECK(v(0) / h == doctest::Approx(a).epsilon(1e-4));  // slides at g (sin - mu cos)
    }
  }
}

TEST_CASE("spring: engages at the knee spline's root, tension only when stretched, released at take-off") {
  const RunSpec s = Spec("biarticular");
  const RobotModel model = s.Model();
  const auto free = Guess(s, InitialGuess::kSequenced);
  const auto tr = SimulateMotion(s, free);
  REQUIRE(tr.ok);
  REQUIRE(tr.engages);
  const JointSplines splines = MakeJointSplines(s.sim);
  const auto knee = splines.ControlPoints<double>(kKnee, s.sim.q_start, free.data(), s.sim.q_final);
  CHECK(splines.basis().Value(knee, tr.engage_time_s) ==
        doctest::Approx(model.spring.activation_angle_rad).epsilon(1e-10));
  CHECK(splines.basis().Value(knee, tr.engage_time_s - 0.002) < model.spring.activation_angle_rad);
  for (int k = 0; k < tr.num_steps; ++k) {
    const bool expected = k * s.sim.dt_s >= tr.engage_time_s && (tr.release_step < 0 || k <= tr.release_step);
    CHECK(static_cast<bool>(tr.spring_engaged[k]) == expected);
    if (tr.spring_engaged[k]) {
      CHECK(tr.spring_tension[k] ==
            doctest::Approx(std::max(0.0, s.spring.stiffness_N_per_m * (tr.spring_length[k] - tr.rest_length_m))));
    } else {
      CHECK(tr.spring_tension[k] == 0.0);
    }
  }
  CHECK(tr.release_step >= tr.takeoff_step);
}

TEST_CASE("conventional and biarticular differ only in the torques for the same motion") {
  const RunSpec conv = Spec("conventional"), bi = Spec("biarticular");
  const auto free = Guess(bi, InitialGuess::kSequenced);
  const auto a = SimulateMotion(conv, free), b = SimulateMotion(bi, free);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  double max_dtau = 0;
  for (int k = 0; k <= a.num_steps; ++k) {
    CHECK((a.q[k] - b.q[k]).norm() == 0.0);
    CHECK((a.v[k] - b.v[k]).norm() == 0.0);
  }
  for (int k = 0; k < a.num_steps; ++k) {
    CHECK((a.impulse[k] - b.impulse[k]).norm() == 0.0);
    max_dtau = std::max(max_dtau, (a.tau[k] - b.tau[k]).norm());
    // The spring's torques: knee flexion, ankle plantar flexion, nothing at the hip.
    if (b.spring_tension[k] > 0) {
      CHECK((b.tau[k] - a.tau[k])(kHip) == doctest::Approx(0.0));
      CHECK((b.tau[k] - a.tau[k])(kKnee) > 0.0);
      CHECK((b.tau[k] - a.tau[k])(kAnkle) > 0.0);
    }
  }
  CHECK(max_dtau > 1.0);
}

TEST_CASE("Jet simulation: same values as double; d z_com(t_f) / dP matches central differences") {
  for (const char* robot : {"conventional", "biarticular"}) {
    const RunSpec s = Spec(robot);
    const RobotModel model = s.Model();
    const JointSplines splines = MakeJointSplines(s.sim);
    const auto x = MakeStart(4, 7, 0.15, s.sim.layout, s.sim.q_start, s.sim.q_final);
    std::vector<Jet> xj(15);
    for (int i = 0; i < 15; ++i) xj[i] = Jet(x[i], i);
    Trajectory<Jet> tj;
    Simulate<Jet>(model, s.sim, splines, xj.data(), &tj);
    const auto td = SimulateMotion(model, s.sim, splines, x);
    REQUIRE(tj.ok);
    REQUIRE(td.ok);
    for (int k = 0; k <= td.num_steps; ++k) {
      for (int i = 0; i < 6; ++i) CHECK(tj.q[k](i).a == doctest::Approx(td.q[k](i)).epsilon(1e-12));
    }
    // Contact/engagement pattern, to detect switches between +-eps.
    auto signature = [](const Trajectory<double>& t) {
      std::vector<int> sig;
      for (int k = 0; k < t.num_steps; ++k)
        sig.push_back((t.impulse[k](0) > 0) + 2 * (t.impulse[k](2) > 0) + 4 * t.spring_engaged[k]);
      return sig;
    };
    const auto sig0 = signature(td);
    int compared = 0, switches = 0;
    // The central difference of z_com(t_f) after 100 steps and their LCP
    // solves is round-off-bound: ~2e-15 m of rounding noise in z_com over
    // 2 eps (worst 8e-10 m/rad absolute, 1.2e-7 relative at eps = 1e-6;
    // 2.5e-6 at 1e-7, 2.8e-8 at 1e-5). Truncation O(eps^2) is ~1e-9 m/rad
    // at eps = 1e-4, so ~1e-13 here. eps stays small so that the contact
    // pattern of +-eps rarely differs from the base motion's (such
    // parameters are skipped). The tolerance 1e-4 relative (floor 1e-7
    // m/rad; |dz/dP| up to 0.16 m/rad) leaves 800x margin; a derivative lost
    // at one contact step or through the LCP is off by far more.
    const double eps = 1e-6;
    for (int i = 0; i < 15; ++i) {
      auto xp = x, xm = x;
      xp[i] += eps;
      xm[i] -= eps;
      const auto tp = SimulateMotion(model, s.sim, splines, xp);
      const auto tm = SimulateMotion(model, s.sim, splines, xm);
      if (signature(tp) != sig0 || signature(tm) != sig0) {
        ++switches;
        continue;
      }
      ++compared;
      const double fd = (tp.com.back()(1) - tm.com.back()(1)) / (2 * eps);
      CHECK(tj.com.back()(1).v[i] == doctest::Approx(fd).epsilon(1e-4).scale(1e-3));
    }
    MESSAGE(std::string(robot) << ": compared " << compared << " components, " << switches << " at switches");
    CHECK(compared >= 10);
  }
}

TEST_CASE("Jets through the engagement root: t*, l0 and the tension match central differences") {
  // A sequenced motion (knee extends before the ankle plantar-flexes), so the
  // spring engages and stretches: the derivatives below go through t*, l0(t*)
  // and the tension law, not just through a slack spring.
  const RunSpec s = Spec("biarticular");
  const RobotModel model = s.Model();
  const JointSplines splines = MakeJointSplines(s.sim);
  const auto x = MakeStart(5, 3, 0.05, s.sim.layout, s.sim.q_start, s.sim.q_final);
  std::vector<Jet> xj(15);
  for (int i = 0; i < 15; ++i) xj[i] = Jet(x[i], i);
  Trajectory<Jet> tj;
  Simulate<Jet>(model, s.sim, splines, xj.data(), &tj);
  REQUIRE(tj.ok);
  REQUIRE(tj.engages);
  REQUIRE(tj.engage_time_s.a > 0.0);
  auto total_tension = [](const auto& t) {
    std::decay_t<decltype(t.spring_tension[0])> sum = t.spring_tension[0] * 0.0;
    for (const auto& T : t.spring_tension) sum += T;
    return sum;
  };
  REQUIRE(total_tension(tj).a > 10.0);  // N, summed over steps: the spring is stretched
  auto engaged_pattern = [](const Trajectory<double>& t) { return t.spring_engaged; };
  const auto base = SimulateMotion(model, s.sim, splines, x);
  // Round-off-bound at this step: the errors grow ~1/eps below 1e-5 (where
  // they are ~1e-9). Worst seen at eps = 1e-7, as Approx measures it
  // (|a - b| / (scale + max(|a|, |b|))): t* 1.3e-7 and l0 1.5e-7 (scale
  // 1e-3; |dt*/dP| <= 0.037 s/rad, |dl0/dP| <= 0.015 m/rad) against 1e-5,
  // 70x margin; the summed tension 6.9e-6 (scale 1 N/rad, up to 700 N/rad)
  // against 1e-4, 14x margin. A tension derivative that missed dl0/dP or
  // dt*/dP would be off by O(1).
  const double eps = 1e-7;
  int compared = 0;
  for (int i = 0; i < 15; ++i) {
    auto xp = x, xm = x;
    xp[i] += eps;
    xm[i] -= eps;
    const auto tp = SimulateMotion(model, s.sim, splines, xp);
    const auto tm = SimulateMotion(model, s.sim, splines, xm);
    // Away from switches: same engaged steps (t* crossing a grid time) only.
    if (engaged_pattern(tp) != engaged_pattern(base) || engaged_pattern(tm) != engaged_pattern(base)) continue;
    ++compared;
    CHECK(tj.engage_time_s.v[i] ==
          doctest::Approx((tp.engage_time_s - tm.engage_time_s) / (2 * eps)).epsilon(1e-5).scale(1e-3));
    CHECK(tj.rest_length_m.v[i] ==
          doctest::Approx((tp.rest_length_m - tm.rest_length_m) / (2 * eps)).epsilon(1e-5).scale(1e-3));
    CHECK(total_tension(tj).v[i] ==
          doctest::Approx((total_tension(tp) - total_tension(tm)) / (2 * eps)).epsilon(1e-4).scale(1.0));
  }
  MESSAGE("engagement derivatives compared on " << compared << " of 15 parameters");
  CHECK(compared >= 10);
}

// Pinned trajectories: values computed by the simulation as of commit be4a286
// (before the fixed-size rewrite of the step), so that no later change can
// alter the physics silently. Tolerance: 1e-12 relative to each value, with a
// floor of 1e-15 of the largest magnitude of its row (values near zero).
namespace {

// Hold-extend guess plus a fixed, generator-free perturbation of +-amp rad.
std::vector<double> PinMotion(const RunSpec& s, double amp) {
  auto x = Guess(s, InitialGuess::kHoldExtend);
  for (size_t i = 0; i < x.size(); ++i) x[i] += amp * ((static_cast<int>(i) * 7 % 11) / 5.0 - 1.0);
  return x;
}

// com and v at t_{N/4}, t_{N/2}, t_N; tau and impulse at steps 5, N/4, N/2,
// N-1; total impulse; t*, l0, take-off step, number of LCP solves.
std::vector<double> Pins(const Trajectory<double>& tr) {
  std::vector<double> p;
  const int N = tr.num_steps;
  for (int k : {N / 4, N / 2, N}) {
    for (int i = 0; i < 2; ++i) p.push_back(tr.com[k](i));
    for (int i = 0; i < 6; ++i) p.push_back(tr.v[k](i));
  }
  for (int k : {5, N / 4, N / 2, N - 1}) {
    for (int i = 0; i < 3; ++i) p.push_back(tr.tau[k](i));
    for (int i = 0; i < 4; ++i) p.push_back(tr.impulse[k](i));
  }
  Vec4<double> sum = Vec4<double>::Zero();
  for (int k = 0; k < N; ++k) sum += tr.impulse[k];
  for (int i = 0; i < 4; ++i) p.push_back(sum(i));
  p.push_back(tr.engage_time_s);
  p.push_back(tr.rest_length_m);
  p.push_back(tr.takeoff_step);
  p.push_back(tr.lcp_solves);
  return p;
}

void CheckPinned(const std::vector<double>& got, const std::vector<double>& want) {
  REQUIRE(got.size() == want.size());
  double scale = 0;
  for (double w : want) scale = std::max(scale, std::abs(w));
  for (size_t i = 0; i < want.size(); ++i) {
    INFO("value " << i);
    CHECK(got[i] == doctest::Approx(want[i]).epsilon(1e-12).scale(1e-3 * scale));
  }
}

}  // namespace

TEST_CASE("pinned trajectories: double values unchanged to 1e-12") {
  struct Case {
    const char* robot;
    const char* task;
    double amp;
    std::vector<double> want;
  };
  const std::vector<Case> cases = {
    {"conventional", "vertical", 0.4,
     {0.17606429985746008, 0.38098167289103319, 0.24701599377621622, 0.17113748030963141,
      -2.2002554716346983, -2.4626250000000005, 6.8278749999999979, -6.214999999999999,
      0.16346416863061114, 0.56717519963553875, 0.38086914242446362, 0.65504729466376732,
      -5.8627019579964523, -8.1219999999999999, 7.2559999999999967, -9.0899999999999981,
      0.12671612939068808, 0.55445181330816018, -0.075630703688222153, 0.0077609432819070942,
      0.55539649859204043, 0, 0, 0, -7.0965049255188113, 1.9551143772503048, -7.0341160579188431,
      0, 0, 0.31206769453484207, 0.044568054494703559, -6.8838317851632311, 14.698090460784048,
      -8.5849003418324159, 0, 0, 0.63196175494848428, -0.052883655516413948, 2.1575313605615456,
      -0.68396994044847159, -0.10441187898405802, 0, 0, 0, 0, 0.63972827685037925,
      2.3646387758350524, 1.758163601283639, 0, 0, 0.22529924608390406, -0.046424699422752021, 0,
      -1.7234470866630526e-18, 21.471682124449661, -1.405359121720664, 0, 0, 38, 41}},
    {"biarticular", "vertical", 0.3,
     {0.17469301877004462, 0.37632602311739682, 0.24577660247143673, 0.18543584443727854,
      -2.2542348008795985, -2.8824687500000001, 6.2086562499999998, -5.8012499999999996,
      0.16353653406586408, 0.56764956062259109, 0.48693637477544055, 0.6941614952895695,
      -5.7133856336974285, -8.4894999999999996, 7.9609999999999985, -9.4574999999999978,
      0.13151301389703557, 0.55503106206870856, 0.20116383007465238, -1.1668673807594701,
      0.7248315926815857, 0, 0, 0, -6.0533194520321292, 2.3149222812499315, -6.3645584638957677, 0,
      0, 0.29182326303679285, 0.029778986469290964, -8.2874827598807403, 14.253059472949523,
      -9.9441344913784455, 0, 0, 0.66587755701236551, -0.043094853474272936, 1.995692104730993,
      -0.84387453713727689, -0.11567542577383083, 0, 0, 0, 0, 0.14985050821349433,
      0.17202291850313678, 0.036416235981814538, 0, 0, 0, 0, 0, 0, 16.146431128212051,
      -0.47985966895528293, 0.17021091438015715, 0.21583036328838995, 38, 38}},
    {"biarticular", "broad", 0.5,
     {0.16921849494165866, 0.3847840367980509, 0.13330784563832337, 0.088084947217198797,
      -1.1686537430159913, -1.276738281250001, 4.6544335937499985, -4.1429687499999996,
      0.13144583293997997, 0.54457905253844874, 0.41166048361358076, 0.029739934724553725,
      -3.0166281759818583, -4.8465624999999992, 4.0943749999999985, -5.4515625000000005,
      -0.075700126976653015, 0.48999184550880748, -0.24929487638426948, -0.062401728443952816,
      1.8752246571989848, 0, 0, 0, -4.5890396983605068, 2.4107724817706186, -5.2635879506628207, 0,
      0, 0.25135713564343515, 0.013152292700664326, -3.235080395699085, 8.2386083493302316,
      -4.6097777190550264, 0, 0, 0.36397633831280107, -0.039022319313019187, 0.86363708365526981,
      0.86911021759999263, 0.43221458607767282, 0, 0, 0.062377669807358767, -0.013187386027828889,
      -0.10239956530834937, 1.0871835850132687, 1.0256248685542764, 0, 0, 0.14230348458252837,
      -0.06066377282776008, 0, -7.8013702936891725e-18, 32.488382103067138, -4.0953909173349565,
      0.26576300510413275, 0.21428385686549872, -1, 160}},
    {"conventional", "broad", 0.6,
     {0.17090754011411385, 0.38893821234977705, 0.13368095359103294, 0.080684803563838489,
      -1.1420120078947895, -1.0143359375000003, 5.0414453124999987, -4.4015624999999998,
      0.13392364136886578, 0.54473172040267659, 0.41019751999929061, 0.026081080856307389,
      -3.0039235703164175, -4.6168749999999985, 3.6537499999999983, -5.2218749999999998,
      -0.067463309986051448, 0.49369519627391401, -0.24347513769866586, -0.057501547227097438,
      1.8255893290452365, 0, 0, 0, -4.9694462332729339, 2.2622790684942942, -5.4924963841614662, 0,
      0, 0.25794135653514944, 0.018486244071488939, -2.626660666209836, 8.5421889922246343,
      -4.0029085842979955, 0, 0, 0.35241681711586165, -0.042639020615395921, 0.91117348206095095,
      0.68912267623413315, 0.16026384414868788, 0, 0, 0.067895446793729636, -0.013587178822783954,
      0.50583699119501446, 2.0745110911431328, 1.6251283231059706, 0, 0, 0.18971668343262355,
      -0.11196852742843405, 0, 8.6176313807205142e-19, 32.600712245590884, -4.0144543737890803, 0,
      0, -1, 160}},
  };
  for (const Case& c : cases) {
    INFO(c.robot << " " << c.task);
    const RunSpec s = ResolveRunSpec({{"robot", c.robot}, {"task", c.task}});
    const auto tr = SimulateMotion(s, PinMotion(s, c.amp));
    REQUIRE(tr.ok);
    CheckPinned(Pins(tr), c.want);
  }
}

TEST_CASE("pinned trajectories: Jet values and derivatives unchanged to 1e-12") {
  const RunSpec s = ResolveRunSpec({{"robot", "biarticular"}, {"task", "vertical"}});
  const auto x = PinMotion(s, 0.3);
  std::vector<Jet> xj(15);
  for (int i = 0; i < 15; ++i) xj[i] = Jet(x[i], i);
  Trajectory<Jet> tj;
  Simulate<Jet>(s.Model(), s.sim, MakeJointSplines(s.sim), xj.data(), &tj);
  REQUIRE(tj.ok);
  const int N = tj.num_steps;
  // Rows: (value, d/dx_0..14) of z_com(t_f), x_com(t_f), tau_knee(N/2),
  // toe normal impulse at N/4, spring rest length l0.
  const Jet* got[] = {&tj.com[N](1), &tj.com[N](0), &tj.tau[N / 2](1), &tj.impulse[N / 4](2),
                      &tj.rest_length_m};
  const std::vector<std::vector<double>> want = {
    {0.55503106206870867, 0.064293019933080189, 0.061334509360255682, -0.047872960374620216,
     -0.016922039331819703, -0.0013708545842663037, -0.098483384609824198, -0.057616308246699506,
     0.10578104574327707, 0.021512126387927613, -0.0025699062378157769, 0.088602460720691001,
     0.11872524725672237, -0.022680982441472503, -0.014827234265632865, -0.00014879492443631328},
    {0.13151301389703546, -0.00012837246202632158, -0.015118604803069535, -0.041963219774366935,
     -0.0090182525972304205, -0.00011894444000434704, 0.0277747494347894, -0.024636230378327753,
     -0.08003642190845503, -0.01405544148731141, -0.00075719081580611204, -0.0032820880962263557,
     -0.016221807290242123, -0.042207913354969165, -0.010946635133984544, -0.00056658678195060084},
    {-0.84387453713727134, 0.26041501298393521, 0.33241884247344639, -1.4401271758333767,
     0.77033089222282192, 0.41708606210690469, 0.53527526637061595, 1.639992642796535,
     -1.4619861822142819, 0.97590658887118198, 0.63137851972855508, 0.059065238876405135,
     0.15858309306063667, -0.3557060639390362, 0.1092423954609047, 0.095292437007136938},
    {0.66587755701237772, 0.16872586042987398, 0.058348531942815446, -0.068997423941733041,
     -0.0038904186387109631, -0, -0.30393588330776011, -0.1752839136167631, 0.088886320566416238,
     0.0061228208700352888, -0, 0.26320266156986677, 0.18214554714591893, -0.074018918295256919,
     -0.0056072269260300919, -0},
    {0.21583036328838995, 0, 0, 0, 0, 0, 0.0064630932694087762, 0.013488985240186017,
     0.0063260325658016387, 0.00027664700294333073, 3.9076713197512905e-11, 0.0071928166023612784,
     0.015011975371584208, 0.0070402808948691713, 0.00030788216614214295, 4.348871658454232e-11},
  };
  for (int r = 0; r < 5; ++r) {
    INFO("row " << r);
    std::vector<double> g{got[r]->a};
    for (int i = 0; i < 15; ++i) g.push_back(got[r]->v[i]);
    CheckPinned(g, want[r]);
  }
}
