#include "core/sim/cvode_integrator.hpp"

#include <cvode/cvode_ls.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/sim/fixed_step_integrator.hpp"

namespace rlx {
namespace {

// CVodeGetReturnFlagName returns malloc'ed memory.
std::string flag_name(char* raw) {
  std::string s = raw ? raw : "?";
  std::free(raw);
  return s;
}

template <typename T>
T* require_created(T* p, const char* call) {
  if (p == nullptr) throw IntegrationError(fmt::format("{} failed: returned NULL", call));
  return p;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(int n, Method method, double rtol, double atol, double max_step)
    : n_(n), method_(method) {
  try {
    if (const int flag = SUNContext_Create(nullptr, &ctx_); flag != 0 || ctx_ == nullptr)
      throw IntegrationError(fmt::format("SUNContext_Create failed (flag {})", flag));
    y_ = require_created(N_VNew_Serial(n, ctx_), "N_VNew_Serial");
    N_VConst(0.0, y_);
    mem_ = require_created(CVodeCreate(method == Method::kBdf ? CV_BDF : CV_ADAMS, ctx_),
                           "CVodeCreate");
    // Before CVodeInit, so that even its errors reach the exception instead of stderr.
    check(CVodeSetErrHandlerFn(mem_, &CvodeIntegrator::error_handler, this), "CVodeSetErrHandlerFn",
          0.0);
    check(CVodeInit(mem_, &CvodeIntegrator::rhs_callback, 0.0, y_), "CVodeInit", 0.0);
    check(CVodeSStolerances(mem_, rtol, atol), "CVodeSStolerances", 0.0);
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData", 0.0);
    check(CVodeSetMaxNumSteps(mem_, kMaxStepsPerPeriod), "CVodeSetMaxNumSteps", 0.0);
    if (max_step > 0.0) check(CVodeSetMaxStep(mem_, max_step), "CVodeSetMaxStep", 0.0);
    if (method == Method::kBdf) {
      // Newton iteration (CVODE's default nonlinear solver) with a dense direct solve and a
      // difference-quotient Jacobian: plants are small (n < 20).
      a_ = require_created(SUNDenseMatrix(n, n, ctx_), "SUNDenseMatrix");
      ls_ = require_created(SUNLinSol_Dense(y_, a_, ctx_), "SUNLinSol_Dense");
      check_ls(CVodeSetLinearSolver(mem_, ls_, a_), "CVodeSetLinearSolver");
    } else {
      // Adams for non-stiff problems: fixed-point (functional) iteration needs no Jacobian.
      nls_ = require_created(SUNNonlinSol_FixedPoint(y_, 0, ctx_), "SUNNonlinSol_FixedPoint");
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver", 0.0);
    }
  } catch (...) {
    release();
    throw;
  }
}

CvodeIntegrator::~CvodeIntegrator() { release(); }

void CvodeIntegrator::release() noexcept {
  // CVodeFree first: it detaches the linear and nonlinear solvers it references.
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(nls_);
  if (ls_) SUNLinSolFree(ls_);
  if (a_) SUNMatDestroy(a_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
  mem_ = nullptr;
  nls_ = nullptr;
  ls_ = nullptr;
  a_ = nullptr;
  y_ = nullptr;
  ctx_ = nullptr;
}

int CvodeIntegrator::rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  const double* yv = N_VGetArrayPointer(y);
  double* dv = N_VGetArrayPointer(ydot);
  ++self->stats_.rhs_evals;
  try {
    self->plant_->rhs(t, yv, self->u_, dv);
  } catch (...) {
    self->rhs_exception_ = std::current_exception();
    return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL and we rethrow
  }
  // Positive = recoverable: CVODE retries with a smaller step, which is what a trial step
  // that overshot into overflow needs; persistent failure becomes an error flag.
  for (int i = 0; i < self->n_; ++i)
    if (!std::isfinite(dv[i])) return 1;
  return 0;
}

void CvodeIntegrator::error_handler(int /*error_code*/, const char* /*module*/,
                                    const char* function, char* msg, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    self->last_message_ = fmt::format("{}: {}", function ? function : "?", msg ? msg : "");
  } catch (...) {
    // Nothing may unwind through CVODE's C frames; the flag still reaches check().
  }
}

void CvodeIntegrator::check(int flag, const char* call, double t) const {
  if (flag >= 0) return;
  std::string what = fmt::format("{} failed: {} (flag {}) at t={}", call,
                                 flag_name(CVodeGetReturnFlagName(flag)), flag, t);
  if (!last_message_.empty()) what += " [" + last_message_ + "]";
  throw IntegrationError(what);
}

void CvodeIntegrator::check_ls(int flag, const char* call) const {
  if (flag >= 0) return;
  throw IntegrationError(fmt::format("{} failed: {} (flag {})", call,
                                     flag_name(CVodeGetLinReturnFlagName(flag)), flag));
}

void CvodeIntegrator::advance(const Plant& plant, double t, double dt, const double* u, double* x) {
  const char* method = method_ == Method::kBdf ? "cvode" : "cvode_adams";
  detail::require_call(method, plant, n_, dt);
  detail::require_finite(method, plant, t, x, n_);
  plant_ = &plant;
  u_ = u;
  rhs_exception_ = nullptr;
  last_message_.clear();
  double* yv = N_VGetArrayPointer(y_);
  for (int i = 0; i < n_; ++i) yv[i] = x[i];

  const double t_end = t + dt;
  check(CVodeReInit(mem_, t, y_), "CVodeReInit", t);
  // ReInit clears the stop time (DEPENDENCIES.md), so set it for every period.
  check(CVodeSetStopTime(mem_, t_end), "CVodeSetStopTime", t);
  // A step this close to round-off cannot advance t; without a floor CVODE shrinks h towards
  // 1e-156 (or spends kMaxStepsPerPeriod steps) before admitting a blow-up. Same floor as dp45.
  check(CVodeSetMinStep(mem_, kMinStepRel * std::max(std::abs(t), std::abs(t_end))),
        "CVodeSetMinStep", t);
  sunrealtype t_ret = t;
  const int flag = CVode(mem_, t_end, y_, &t_ret, CV_NORMAL);

  // ReInit zeroes CVODE's counters, so these are this period's figures.
  long n_steps = 0, n_err_fails = 0, n_solve_fails = 0;
  check(CVodeGetNumSteps(mem_, &n_steps), "CVodeGetNumSteps", t_ret);
  check(CVodeGetNumErrTestFails(mem_, &n_err_fails), "CVodeGetNumErrTestFails", t_ret);
  check(CVodeGetNumStepSolveFails(mem_, &n_solve_fails), "CVodeGetNumStepSolveFails", t_ret);
  stats_.steps += n_steps;
  stats_.rejected_steps += n_err_fails + n_solve_fails;

  if (rhs_exception_) std::rethrow_exception(rhs_exception_);
  if (flag < 0) {
    sunrealtype t_cur = t_ret;
    CVodeGetCurrentTime(mem_, &t_cur);
    check(flag, "CVode", t_cur);
  }
  for (int i = 0; i < n_; ++i) x[i] = yv[i];
  detail::require_finite(method, plant, t_end, x, n_);
}

}  // namespace rlx
