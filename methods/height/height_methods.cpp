// Registration of the plant height methods (lettuce-kinect 2.6.1, corn-kinect,
// corn-tof 2.4.1). Each family lives in its own header/source pair.
#include "methods/height/absolute_soil.hpp"
#include "methods/method.hpp"

namespace tb {

void register_height_methods(MethodCatalogue& registry) { register_height_lettuce(registry); }

}  // namespace tb
