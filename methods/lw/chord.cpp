#include "methods/lw/chord.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "methods/common/pca.hpp"

namespace tb {
namespace {

constexpr const char* kId = "lw.chord";

const OptionBinder<ChordOptions>& binder() {
  static const OptionBinder<ChordOptions> b = [] {
    OptionBinder<ChordOptions> o;
    o.option("use_sample_key_points", &ChordOptions::use_sample_key_points, 0, 1, "",
             "take the key points from the sample where it has them, else the automatic PCA-box rule",
             "eggplant-lw 2.2 (p_lstart picked by hand)");
    return o;
  }();
  return b;
}

}  // namespace

ChordResult lw_chord(const Sample& leaf, const ChordOptions& options) {
  const PcaFrame frame = pca_frame(leaf.cloud.points, kId);
  ChordResult r;
  r.key_points = leaf_key_points(leaf, frame, options.use_sample_key_points);
  r.leaf_length = (r.key_points.length_end - r.key_points.length_start).norm();
  r.leaf_width = (r.key_points.width_end - r.key_points.width_start).norm();
  // Zero is no chord but a sample whose key points are wrong.
  if (!(r.leaf_length > 0.0)) fail(fmt::format("{}: length: the two key points coincide", kId));
  if (!(r.leaf_width > 0.0)) fail(fmt::format("{}: width: the two key points coincide", kId));
  return r;
}

void register_lw_chord(MethodCatalogue& registry) {
  Method m;
  m.id = kId;
  m.level = Level::Leaf;
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"eggplant-lw", "1 (refs 3-6)"};
  m.summary = "straight distances between the length key points and between the width key points (a baseline)";
  m.options = binder().specs();
  m.measure = [](const Sample& s, const MethodCall& call) {
    const auto r = lw_chord(s, binder().apply(kId, call.settings));
    Measurement out;
    out.values[Trait::LeafLength] = r.leaf_length;
    out.values[Trait::LeafWidth] = r.leaf_width;
    out.notes.push_back(r.key_points.note());
    return out;
  };
  registry.add(std::move(m));
}

}  // namespace tb
