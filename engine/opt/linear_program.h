// A small dense linear program, solved by GLPK's simplex (dual, then
// primal if that fails):
//   maximize  c . x  subject to  A x <= b,  lower <= x <= upper.
// GLPK (Debian's libglpk) is a well-kept simplex; the programs here are the
// trust-region steps of engine/opt/ridge_walk.h (tens of columns, up to a
// few thousand rows), which it solves in milliseconds. GLPK keeps its
// environment thread-local (Debian's build: glp_config("TLS") is
// "_Thread_local"), so runs on several threads may each solve their own
// programs; LinearProgramsAreReentrant() says so, and a test checks it.
#pragma once

#include <Eigen/Core>
#include <string>

namespace jumpsweep {

struct LinearProgram {
  Eigen::VectorXd c;       // (n) objective
  Eigen::MatrixXd A;       // (m x n)
  Eigen::VectorXd b;       // (m)
  Eigen::VectorXd lower;   // (n)
  Eigen::VectorXd upper;   // (n)
};

struct LpSolution {
  bool solved = false;     // an optimal basic solution was found
  Eigen::VectorXd x;       // (n), when solved
  double objective = 0;    // c . x
  std::string status;      // GLPK's status when not solved
};

LpSolution SolveLinearProgram(const LinearProgram& lp);

// Whether the GLPK linked is built with thread-local storage.
bool LinearProgramsAreReentrant();

}  // namespace jumpsweep
