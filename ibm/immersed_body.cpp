#include "ibm/immersed_body.hpp"

namespace shapeflow::ibm {

ImmersedBody ImmersedBody::of(std::shared_ptr<const Shape> shape, double spacing) {
  ImmersedBody body;
  body.markers = shape->surface_markers(spacing);
  body.shape = std::move(shape);
  return body;
}

}  // namespace shapeflow::ibm
