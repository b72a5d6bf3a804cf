#pragma once
// Private to core/sim: the one RAII wrapper of SUNDIALS CVODE (docs/architecture.md, principle 2),
// built through make_integrator() as `cvode` (BDF + Newton + dense LU) or `cvode_adams`
// (Adams-Moulton + fixed-point iteration, for non-stiff plants).
#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>

#include "core/sim/integrator.hpp"

namespace rlx {

class CvodeIntegrator final : public Integrator {
 public:
  enum class Method { kBdf, kAdams };

  // Creates every SUNDIALS object once; a failing call throws IntegrationError naming it.
  CvodeIntegrator(int n, Method method, double rtol, double atol, double max_step);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // u jumps between control periods, so each call re-initialises CVODE at (t, x) (order 1,
  // fresh step-size estimate) and integrates in CV_NORMAL mode with stop time t + dt, which
  // makes it land exactly on t + dt instead of interpolating past it.
  void advance(const Plant& plant, double t, double dt, const double* u, double* x) override;
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return method_ == Method::kBdf ? "cvode" : "cvode_adams"; }

  // Per CVode() call (SUNDIALS' default of 500 is too few for a long single period).
  static constexpr long kMaxStepsPerPeriod = 100000;
  // Smallest internal step, relative to |t|: 10 machine epsilons.
  static constexpr double kMinStepRel = 10 * 2.220446049250313e-16;

 private:
  static int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* user_data);
  // Throws IntegrationError for a negative CVODE flag: "<call> failed: CV_NAME (flag f) ...".
  void check(int flag, const char* call, double t) const;
  void check_ls(int flag, const char* call) const;
  void release() noexcept;

  int n_;
  Method method_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix a_ = nullptr;             // BDF only
  SUNLinearSolver ls_ = nullptr;      // BDF only
  SUNNonlinearSolver nls_ = nullptr;  // Adams only (BDF uses CVODE's default Newton)
  void* mem_ = nullptr;

  // Valid during advance() only: what the rhs callback needs.
  const Plant* plant_ = nullptr;
  const double* u_ = nullptr;
  std::exception_ptr rhs_exception_;  // a throwing rhs must not unwind through C frames
  std::string last_message_;          // CVODE's own text for the last error or warning
  IntegratorStats stats_;
};

}  // namespace rlx
