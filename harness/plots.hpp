// Small PNG charts for reports, drawn with OpenCV: a scatter of estimate
// against truth with the identity line, one colour per method, a
// Bland-Altman chart (difference against mean, with bias and 95 % limits),
// and a critical-difference style ranking diagram (`select`).
// Encoded in memory, so the caller writes the file atomically.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tb {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<bool> highlight = {};  // points drawn as filled, larger markers (may be empty)
};

struct PlotSpec {
  std::string title;
  std::string x_label, y_label;
  bool identity_line = true;      // y = x (scatter of estimate vs truth)
  std::vector<double> h_lines;    // horizontal reference lines (Bland-Altman bias, limits)
  bool connect = false;           // join each series' points in x order (sweeps)
  int width = 900, height = 640;
};

// PNG bytes of an 8-bit BGR image (rows `stride` bytes apart).
[[nodiscard]] std::string encode_png_bgr(const unsigned char* bgr, int width, int height, std::size_t stride);

// PNG bytes. Non-finite points are skipped; empty series draw an empty frame.
[[nodiscard]] std::string plot_png(const PlotSpec& spec, const std::vector<PlotSeries>& series);

// A critical-difference style diagram (Demsar 2006): the methods placed on one
// axis by their score, labels to the left (first half of the ranking) and
// right, and a bar under the axis joining each run of methods that the data
// does not separate.
struct CdMethod {
  std::string label;  // ASCII (plot fonts)
  double position;    // on the axis, axis units (non-finite: drawn at the axis' end)
};
struct CdDiagramSpec {
  std::string title, axis_label;
  std::vector<CdMethod> methods;                          // rank order
  std::vector<std::pair<std::size_t, std::size_t>> bars;  // first and last index into methods
  double rope = 0.0;                                      // axis units: a scale bar of this length (0: none)
  std::string rope_label;
  int width = 1200;
};
[[nodiscard]] std::string cd_diagram_png(const CdDiagramSpec& spec);

}  // namespace tb
