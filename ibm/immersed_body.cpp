#include "ibm/immersed_body.hpp"

namespace shapeflow::ibm {

ImmersedBody ImmersedBody::of(std::shared_ptr<const Shape> shape, double spacing,
                              double retraction) {
  ImmersedBody body;
  body.markers = shape->surface_markers(spacing);
  for (std::size_t l = 0; l < body.markers.size(); ++l)
    body.markers.position[l] -= retraction * body.markers.normal[l];
  body.shape = std::move(shape);
  return body;
}

}  // namespace shapeflow::ibm
