// The unilateral contact set (unilateral.py): the loop is a template in the header.
#include "unilateral.hpp"

namespace stickinsect {

Vector normal_components(const FootMatrix& vectors, const FootMatrix& normals) {
  Vector out(vectors.rows());
  for (Eigen::Index k = 0; k < vectors.rows(); ++k)
    out[k] = vectors(k, 0) * normals(k, 0) + vectors(k, 1) * normals(k, 1) + vectors(k, 2) * normals(k, 2);
  return out;
}

}  // namespace stickinsect
