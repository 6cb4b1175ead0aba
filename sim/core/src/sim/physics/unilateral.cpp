// The unilateral contact set (unilateral.py): the loop is a template in the header.
#include "sim/physics/unilateral.hpp"

namespace stickinsect {

Vector normal_components(const FootMatrix& vectors, const FootMatrix& normals) {
  Vector out(vectors.rows());
  for (Eigen::Index k = 0; k < vectors.rows(); ++k) out[k] = einsum_dot(vectors, normals, k);
  return out;
}

}  // namespace stickinsect
