// Time stepping: statics, flight, stance momentum, contact, springs, Jets.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "engine/contact/stewart_trinkle.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/run_motion.h"
#include "engine/sim/simulate_jet.h"
#include "engine/sim/summary.h"

#include "tests/hold_motion.h"

using namespace jumpsweep;

namespace {

RunSpec Spec(const std::string& robot = "biarticular", double dt = 0.005) {
  return ResolveRunSpec({{"robot", robot}, {"dt", dt}});
}

std::vector<double> Guess(const RunSpec& s, InitialGuess g) {
  return MakeInitialGuess(g, s.sim.layout, s.sim.q_start, s.sim.q_final);
}

// Free points at q_start; with q_final = q_start too, the joints never move.
std::vector<double> Hold(RunSpec* s) { return testing::HoldMotion(s); }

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

// MODEL.md §4, §9: the step propagates the centroidal momentum exactly and
// inverts it at the predicted end configuration. The angular momentum about
// the COM depends on the joint angles and velocities only (not on the
// base's pose), which are exact at t_{k+1}, so it is conserved to rounding;
// the linear momentum depends on the foot's angle too, predicted to O(h^2)
// per step, so the COM's mean acceleration error is second order. (The plain
// Stewart-Trinkle step, M at q_k, was first order: a few tenths of g per step
// on this motion, halving with h.)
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
  // Conserved to rounding, and second order: a quarter when h halves.
  CHECK(drift[0] < 1e-12);
  CHECK(drift[1] < 1e-12);
  CHECK(acc_err[0] < 1e-3);
  CHECK(acc_err[1] < 0.35 * acc_err[0]);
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
  // The spring acts over the steps from the one containing t* to the release
  // step; its tension is recorded at t_k once t_k >= t*.
  for (int k = 0; k < tr.num_steps; ++k) {
    const double h = s.sim.dt_s;
    const bool expected = (k + 1) * h > tr.engage_time_s && (tr.release_step < 0 || k <= tr.release_step);
    CHECK(static_cast<bool>(tr.spring_engaged[k]) == expected);
    if (tr.spring_engaged[k] && k * h >= tr.engage_time_s) {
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

// Pinned trajectories: values computed by the simulation of model version 3
// (the momentum-form step of MODEL.md §4), so that no later change can alter
// the physics silently (JUMPSWEEP_PRINT_PINS=1 prints them after a
// deliberate change). Tolerance: 1e-12 relative to each value, with a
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

// JUMPSWEEP_PRINT_PINS=1 prints the values (17 digits) to regenerate the
// pins after a deliberate change of the physics (a new model version).
void CheckPinned(const std::vector<double>& got, const std::vector<double>& want) {
  if (std::getenv("JUMPSWEEP_PRINT_PINS")) {
    std::printf("PINS");
    for (double g : got) std::printf(" %.17g", g);
    std::printf("\n");
  }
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
     {0.17403959999417815, 0.38083569728629824, 0.24806884116713573, 0.17116476677368916,
      -2.2014934336326042, -2.4626250000000005, 6.8278749999999979, -6.214999999999999,
      0.15502194630069771, 0.5644417934542123, 0.35477456245326577, 0.6234762603294135,
      -5.8638151622502583, -8.1219999999999999, 7.2559999999999967, -9.0899999999999981,
      0.11778120551071913, 0.55400327772356273, -0.08334095389632433, 0.007948688731908328,
      0.61152491345150128, 0, 0, 0, -7.0365571672956229, 1.912804745767845, -6.9869859950045665, 0,
      0, 0.30985818539513627, 0.044526599547752059, -6.7697479867157559, 14.369347150661943,
      -8.385023116382591, 0, 0, 0.62157482017312304, -0.056688521974324238, 2.1049282983977053,
      -0.59394871575355546, -0.049303458897071883, 0, 0, 0, 0, 0.6257113864273085,
      2.3212107367463171, 1.7090103102653271, 0, 0, 0.22378652951538153, -0.047721681888213144, 0,
      1.7234654605445901e-18, 21.4629854306719, -1.4979629764753826, 0, 0, 38, 43}},
    {"biarticular", "vertical", 0.3,
     {0.17258583966663482, 0.37616653470582406, 0.24651199189357559, 0.18510931139067288,
      -2.2517910714917195, -2.8824687500000001, 6.2086562499999998, -5.8012499999999996,
      0.15490139297388883, 0.56493482161689568, 0.45968621950727695, 0.66623734133775026,
      -5.715149233458777, -8.4894999999999996, 7.9609999999999985, -9.4574999999999978,
      0.12232626093686633, 0.55013953903029122, -0.090991148664864158, -0.086638225366402866,
      0.66586760957662705, 0, 0, 0, -6.0170105569670458, 2.2937894801961001, -6.3362612324996928,
      0, 0, 0.29057244859351683, 0.029693175636917018, -8.1659494433190396, 13.966144905366956,
      -9.7491543613170926, 0, 0, 0.65657115399317945, -0.047169934058613069, 1.940466445644053,
      -0.75132556350755264, -0.062996919059870371, 0, 0, 0, 0, 5.5291107066836913,
      40.124398274391616, 32.461356229036468, 0, 0, 5.0442368331471377, -1.0549449363857153, 0,
      1.7406865736639353e-18, 20.975573197029327, -1.6182821637785445, 0.17021091438015715,
      0.21583036328838995, 38, 39}},
    {"biarticular", "broad", 0.5,
     {0.16797087754769494, 0.38467415654648024, 0.13302855190414223, 0.08782403072469859,
      -1.1643720786000784, -1.276738281250001, 4.6544335937499985, -4.1429687499999996,
      0.12537382424336929, 0.54369661664955582, 0.4080067754800169, 0.031540292091446299,
      -2.9891932231716565, -4.8465624999999992, 4.0943749999999985, -5.4515625000000005,
      -0.086786692919841618, 0.48213622138668566, -0.2387017264827378, -0.076731093899336356,
      2.0381380262968718, 0, 0, 0, -4.5760247073678517, 2.4049937418465674, -5.2544387984874765, 0,
      0, 0.25095418261796926, 0.013081681161225394, -3.2160746523805224, 8.1253764556852595,
      -4.5583406592090778, 0, 0, 0.36094671114546922, -0.040539908834164987, 0.83602697748942312,
      0.87743928028171336, 0.41159599042387429, 0, 0, 0.066260381544085728, -0.01410175892841244,
      0.24906849146348908, 1.8703073551160267, 1.5502331371383935, 0, 0, 0.16432016835083726,
      -0.09859210101050235, 0, -5.2777284705572058e-21, 32.140181537068699, -4.218852810745215,
      0.26576300510413275, 0.21428385686549872, -1, 160}},
    {"conventional", "broad", 0.6,
     {0.16970642147874854, 0.38883692671685394, 0.1335450612187298, 0.080559820245192343,
      -1.1392453097103439, -1.0143359375000003, 5.0414453124999987, -4.4015624999999998,
      0.12793471196918149, 0.54389106169563672, 0.40662318558394162, 0.027835738138280813,
      -2.9771392602380278, -4.6168749999999985, 3.6537499999999983, -5.2218749999999998,
      -0.077900147892440472, 0.48581333137438643, -0.17341173681135452, -0.074642805246869545,
      2.0763033726307123, 0, 0, 0, -4.9517713226225979, 2.252997325072664, -5.4798150116692259, 0,
      0, 0.2573671227511628, 0.018416937489500133, -2.6096269689684144, 8.4119501699898862,
      -3.9488576102738682, 0, 0, 0.34897160172252717, -0.04404887553137489, 0.88510425934064552,
      0.7274045301586276, 0.17250529802746728, 0, 0, 0.071548099442168889, -0.01452324775212434,
      0.31626794671038239, 1.548607583446866, 1.1869551432225691, 0, 0, 0.16578379631357065,
      -0.099470277788142394, 0, -8.6183652937454939e-19, 32.149535965049225, -4.0191660760564556,
      0, 0, -1, 160}},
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
    {0.55013953903029045, -0.010437856453530677, -0.0015223985606103224, 0.01822245707438068,
      0.0037590383142910916, -0.00022596318940472216, -0.039114077601224199,
      -0.0022218353400406472, 0.051211554485715481, 0.0089085447519575822, 0.00033043880048826515,
      -0.0075968800688646304, 0.0037634671839498856, 0.021717568165135863, 0.004708010552821512,
      0.00020487284531814864},
    {0.12232626093686905, 0.0022159780036255725, -0.012317449029761021, -0.044448679483865453,
      -0.0089805877279701095, -9.7263481766684157e-05, 0.024713281298661082, -0.028442267584227243,
      -0.07696609871604683, -0.010893542852160652, -0.00011637065881820574, 0.0067809129887045384,
      -0.0091560874394937646, -0.043473425110932405, -0.0093249345515661209, -0.00015126474943030085},
    {-0.75132556350772584, 0.2661044362112801, 0.3666212324861936, -1.4866435435533532,
      0.74474683078533221, 0.42603632925492185, 0.51776407055441553, 1.578590070984502,
      -1.507686636242318, 0.96760352082257617, 0.63906709249504934, 0.046116476963426412,
      0.18344979218221413, -0.35185514536316154, 0.081489074650027693, 0.1075187817978582},
    {0.65657115399318033, 0.16981740486595756, 0.058935796405309569, -0.069271570616073877,
      -0.0039044674732172558, -0, -0.29566297965027599, -0.18090011452969171, 0.083054673391641173,
      0.0059352726274641008, -0, 0.25840333684816191, 0.18355977458899744, -0.070951000306471043,
      -0.0054698253178394295, -0},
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
