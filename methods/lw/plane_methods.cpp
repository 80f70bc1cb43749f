// Registration of the cutting-plane family of length and width methods:
// lw.cross_section and lw.cutting_plane (eggplant-lw 2.2), lw.chord (the
// baseline of eggplant-lw 1) and lw.boundary_polygon (corn-tof 2.4.2,
// Alg. 4). Each method lives in its own header/source pair.
#include "methods/lw/boundary_polygon.hpp"
#include "methods/lw/chord.hpp"
#include "methods/lw/cross_section.hpp"
#include "methods/lw/cutting_plane.hpp"
#include "methods/method.hpp"

namespace tb {

void register_lw_plane_methods(MethodCatalogue& registry) {
  register_lw_cross_section(registry);
  register_lw_cutting_plane(registry);
  register_lw_boundary_polygon(registry);
  register_lw_chord(registry);
}

}  // namespace tb
