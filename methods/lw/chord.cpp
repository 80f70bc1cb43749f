#include "methods/lw/chord.hpp"

#include "core/error.hpp"
#include "methods/common/pca.hpp"

namespace tb {
namespace {
constexpr const char* kId = "lw.chord";
}

ChordResult lw_chord(const Sample& leaf, const ChordOptions& options) {
  ChordOptions::table().check(options);
  const PcaFrame frame = pca_frame(leaf.cloud.points, kId);
  ChordResult r;
  r.key_points = leaf_key_points(leaf, frame, options.use_sample_key_points);
  r.leaf_length = (r.key_points.length_end - r.key_points.length_start).norm();
  r.leaf_width = (r.key_points.width_end - r.key_points.width_start).norm();
  // Zero is no chord but a sample whose key points are wrong.
  if (!(r.leaf_length > 0.0)) fail("length: the two key points coincide");
  if (!(r.leaf_width > 0.0)) fail("width: the two key points coincide");
  return r;
}

Method lw_chord_method() {
  return make_method<ChordOptions>(
      {.id = kId,
       .level = Level::Leaf,
       .traits = {Trait::LeafLength, Trait::LeafWidth},
       .citation = {"eggplant-lw", "1 (refs 3-6)"},
       .summary = "straight distances between the length key points and between the width key points (a baseline)"},
      [](const Sample& s, const ChordOptions& o) {
        const auto r = lw_chord(s, o);
        Measurement out;
        out.values[Trait::LeafLength] = r.leaf_length;
        out.values[Trait::LeafWidth] = r.leaf_width;
        out.notes.push_back(r.key_points.note());
        return out;
      });
}

}  // namespace tb
