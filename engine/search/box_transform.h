// A bijection-like map from all of R^n onto a box, so that CMA-ES can search
// unconstrained and every point it samples is judged as it is, with no
// penalty for leaving the box (Hansen's "BoundTransform" of pycma,
// cma.transformations.BoxConstraintsLinQuadTransformation).
//
// Per coordinate with bounds [l, u] and a margin a = min((u - l)/2,
// (1 + |l|)/20) at the lower face (b likewise at the upper, with |u|), y is
// first reflected periodically into [l - a, u + b] (period 2 (u - l + a +
// b)), then
//   x = l + (y - (l - a))^2 / (4 a)   for y < l + a   (quadratic: x in [l, l + a])
//   x = u - (y - (u + b))^2 / (4 b)   for y > u - b
//   x = y                             otherwise (the identity inside).
// The map is C^1 and the identity away from the faces; a face x = l is the
// image of a whole neighbourhood of y = l - a, so points on the faces (where
// the best jumps put their squat: hip and knee at their joint limits) are
// sampled with positive probability instead of only by a clamp that the
// ranking penalizes.
#pragma once

#include <vector>

#include "engine/search/motion_score.h"

namespace jumpsweep::search {

// x(y): the point in the box that y stands for.
std::vector<double> ToBox(const SearchBox& box, const std::vector<double>& y);

// A y with ToBox(y) = x, for x in the box (the one in [l - a, u + b]).
std::vector<double> FromBox(const SearchBox& box, const std::vector<double>& x);

}  // namespace jumpsweep::search
