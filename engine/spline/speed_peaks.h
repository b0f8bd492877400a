// The exact extrema of a joint velocity qdot(t) over the whole motion, from
// the spline's polynomial pieces (MODEL.md §7: velocity limits are judged on
// the continuous spline, not at the samples).
//
// On a knot span [u_s, u_{s+1}) a degree-p B-spline is one polynomial, so
// qdot is a polynomial of degree p - 1 there and its interior extrema are
// the roots of qddot, of degree p - 2 (a cubic for the quintic of MODEL.md
// §5). With qddot(u_s + s) = sum_{m=0}^{p-2} q^(m+2)(u_s) s^m / m! (the
// Taylor series of a polynomial, exact), the roots in (0, u_{s+1} - u_s)
// are bracketed between the roots of its derivative (found the same way,
// recursively down to degree 1) and refined by bisection to machine
// precision. max_t |qdot(t)| is then the largest |qdot| at those roots and
// at the knots (where qdot is continuous: simple knots, p >= 2).
//
// For a Jet spline the peak value qdot(t*) evaluated at the double t* has
// the exact derivative: at an interior extremum qddot(t*) = 0, so dt*/dP
// does not enter (envelope theorem), and knots do not move.
#pragma once

#include <vector>

#include "engine/spline/bspline.h"

namespace jumpsweep {

// The times (s) at which |qdot| can be largest: every knot of [0, t_final]
// and every root of qddot inside a span, in increasing order.
// ctrl: the basis' num_ctrl() control points (rad).
std::vector<double> SpeedCriticalTimes(const BSplineBasis& basis, const double* ctrl);

// Slots per joint for SpeedCriticalTimes on this basis: the knots (spans + 1)
// plus at most p - 2 roots of qddot per span. A fixed bound, for residual
// layouts.
int MaxSpeedCriticalTimes(const BSplineBasis& basis);

struct SpeedPeak {
  double time_s = 0;       // where |qdot| is largest (the first such time)
  double velocity = 0;     // qdot there (signed), rad/s
};

// max_t |qdot(t)| over [0, t_final], exactly (to rounding).
SpeedPeak MaxSpeed(const BSplineBasis& basis, const double* ctrl);

}  // namespace jumpsweep
