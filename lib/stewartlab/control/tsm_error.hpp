#pragma once
// The TSM-like generalized error of the paper, shared by the TSMC prototype (eq. 11) and the
// CTSMC (eq. 13):
//   eq. (8): r = q_dot^d - Lambda sig(e)^alpha,   r_dot = q_ddot^d - Lambda e_r
//   eq. (9): s = q_dot' - r
// with e = q' - q^d and the singularity-free e_r of eq. (7).
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// The terminal sliding mode's parameters, the same in eq. (11) and eq. (13) (the paper's values
// as defaults).
struct TsmGains {
  Vec6 Lambda = Vec6::Ones();        // diag of Lambda, eq. (6)
  double alpha = 0.6;                // p1 / p2, eq. (6)
  double beta = 0.6;                 // exponent of the TSM feedback
  double xi = 1e-3;                  // eq. (7) singularity guard (m, rad); not printed: a choice
  Vec6 K1 = Vec6::Constant(5000.0);  // diag of K1
  Vec6 K2 = Vec6::Constant(5000.0);  // diag of K2

  // The paper's conditions: alpha, beta in (0, 1), gains positive definite, xi > 0.
  void validate(const std::string& where) const;
};

// sig(y)^gamma = |y|^gamma sign(y), element-wise.
Vec6 sig(const Vec6& y, double gamma);

// eq. (7): e_r,i = alpha |e_i|^(alpha-1) e_dot_i    if |e_i| >= xi and e_dot_i != 0
//                  alpha xi^(alpha-1) e_dot_i        if |e_i| <  xi and e_dot_i != 0
//                  0                                 if e_dot_i = 0
Vec6 singularity_free_rate(const Vec6& e, const Vec6& e_dot, double alpha, double xi);

// sig(e)^alpha and e_r of eq. (7) together: they share |e|^alpha, since
// |e|^(alpha-1) = |e|^alpha / |e| for |e| >= xi > 0 (pow is most of a law's cost).
void tsm_terms(const Vec6& e, const Vec6& e_dot, double alpha, double xi, Vec6& sig_e, Vec6& e_r);

struct TsmError {
  Vec6 e;      // q' - q^d
  Vec6 e_dot;  // q_dot' - q_dot^d
  Vec6 r;      // command vector
  Vec6 r_dot;
  Vec6 s;  // generalized error
};

TsmError tsm_error(const Measurement& m, const Reference& ref, const TsmGains& gains);

// The TSM-type feedback -K1 s - K2 sig(s)^beta (Remark 4).
Vec6 tsm_feedback(const TsmGains& gains, const Vec6& s);

}  // namespace stewartlab
