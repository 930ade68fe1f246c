#pragma once
// The TSM-like generalized error of the paper, shared by the TSMC prototype (eq. 11) and the
// CTSMC (eq. 13):
//   eq. (8): r = q_dot^d - Lambda sig(e)^alpha,   r_dot = q_ddot^d - Lambda e_r
//   eq. (9): s = q_dot' - r
// with e = q' - q^d and the singularity-free e_r of eq. (7).
#include "stewartlab/control/controller.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// sig(y)^gamma = |y|^gamma sign(y), element-wise.
Vec6 sig(const Vec6& y, double gamma);

// eq. (7): e_r,i = alpha |e_i|^(alpha-1) e_dot_i    if |e_i| >= xi and e_dot_i != 0
//                  alpha xi^(alpha-1) e_dot_i        if |e_i| <  xi and e_dot_i != 0
//                  0                                 if e_dot_i = 0
Vec6 singularity_free_rate(const Vec6& e, const Vec6& e_dot, double alpha, double xi);

// sig(e)^alpha and e_r of eq. (7) together: they share |e|^alpha, since
// |e|^(alpha-1) = |e|^alpha / |e| for |e| >= xi > 0 (pow is most of a law's cost).
void tsm_terms(const Vec6& e, const Vec6& e_dot, double alpha, double xi, Vec6& sig_e,
               Vec6& e_r);

struct TsmError {
  Vec6 e;      // q' - q^d
  Vec6 e_dot;  // q_dot' - q_dot^d
  Vec6 r;      // command vector
  Vec6 r_dot;
  Vec6 s;      // generalized error
};

// Lambda is the diagonal of the positive definite gain.
TsmError tsm_error(const Measurement& m, const Reference& ref, const Vec6& Lambda, double alpha,
                   double xi);

}  // namespace stewartlab
