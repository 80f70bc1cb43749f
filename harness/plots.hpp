// Small PNG charts for reports, drawn with OpenCV: a scatter of estimate
// against truth with the identity line, one colour per method, and a
// Bland-Altman chart (difference against mean, with bias and 95 % limits).
// Encoded in memory, so the caller writes the file atomically.
#pragma once

#include <cstddef>
#include <string>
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

}  // namespace tb
