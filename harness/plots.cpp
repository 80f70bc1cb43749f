#include "harness/plots.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <png.h>

#include "core/error.hpp"

namespace tb {
namespace {

// Tableau-10 colours (BGR), distinguishable and colour-blind tolerable.
const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188},  {207, 190, 23}};

// "Nice" tick step for a range: 1, 2 or 5 times a power of ten.
double tick_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.5, int thick = 1,
          cv::Scalar colour = {30, 30, 30}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thick, cv::LINE_AA);
}

std::string encode_png(const cv::Mat& bgr) {
  return encode_png_bgr(bgr.data, bgr.cols, bgr.rows, bgr.step[0]);
}

}  // namespace

// libpng's simplified API. Not OpenCV's imgcodecs: it links GDAL and a
// hundred other libraries and adds 0.12 s to every start of the binary.
std::string encode_png_bgr(const unsigned char* bgr, int width, int height, std::size_t stride) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_BGR;
  const auto row = static_cast<png_int_32>(stride);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, bgr, row, nullptr))
    fail(std::string("plots: PNG encoding failed: ") + image.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, bgr, row, nullptr))
    fail(std::string("plots: PNG encoding failed: ") + image.message);
  out.resize(size);
  return out;
}

std::string plot_png(const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 100, right = 220, top = 50, bottom = 60;
  const cv::Rect area(left, top, spec.width - left - right, spec.height - top - bottom);

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  for (double h : spec.h_lines)
    if (std::isfinite(h)) y0 = std::min(y0, h), y1 = std::max(y1, h);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (spec.identity_line) {  // same range on both axes so y = x is the diagonal
    x0 = y0 = std::min(x0, y0);
    x1 = y1 = std::max(x1, y1);
  }
  const auto pad = [](double& lo, double& hi) {
    // A range that is zero up to rounding (one point, or estimate == truth
    // to the last bit) is widened about its value; otherwise 5 % margins.
    const double r = hi - lo, scale = std::max(std::abs(lo), std::abs(hi));
    const double m = r > 1e-9 * scale ? 0.05 * r : (scale > 0 ? 0.05 * scale : 1.0);
    lo -= m;
    hi += m;
  };
  pad(x0, x1);
  pad(y0, y1);
  const auto px = [&](double x) { return area.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * area.width)); };
  const auto py = [&](double y) {
    return area.y + area.height - static_cast<int>(std::lround((y - y0) / (y1 - y0) * area.height));
  };

  // Grid and ticks.
  const double xs = tick_step(x1 - x0, 6), ys = tick_step(y1 - y0, 6);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 && xs > 0; t += xs) {
    cv::line(img, {px(t), area.y}, {px(t), area.y + area.height}, {235, 235, 235}, 1);
    text(img, fmt::format("{:.4g}", std::abs(t) < 1e-12 * xs ? 0.0 : t), {px(t) - 18, area.y + area.height + 20}, 0.45);
  }
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 && ys > 0; t += ys) {
    cv::line(img, {area.x, py(t)}, {area.x + area.width, py(t)}, {235, 235, 235}, 1);
    const auto label = fmt::format("{:.4g}", std::abs(t) < 1e-12 * ys ? 0.0 : t);
    int base = 0;
    const auto size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base);
    text(img, label, {area.x - 6 - size.width, py(t) + 5}, 0.45);
  }
  cv::rectangle(img, area, {60, 60, 60}, 1);
  if (spec.identity_line) {
    cv::line(img, {px(x0), py(x0)}, {px(x1), py(x1)}, {120, 120, 120}, 1, cv::LINE_AA);
    text(img, "y = x", {px(x1) - 50, py(x1) + 18}, 0.45, 1, {120, 120, 120});
  }
  for (double h : spec.h_lines)
    if (std::isfinite(h)) cv::line(img, {area.x, py(h)}, {area.x + area.width, py(h)}, {150, 150, 150}, 1, cv::LINE_AA);

  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto colour = kPalette[k % std::size(kPalette)];
    const auto& s = series[k];
    if (spec.connect) {
      std::vector<std::pair<double, double>> xy;
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) xy.emplace_back(s.x[i], s.y[i]);
      std::sort(xy.begin(), xy.end());
      for (std::size_t i = 1; i < xy.size(); ++i)
        cv::line(img, {px(xy[i - 1].first), py(xy[i - 1].second)}, {px(xy[i].first), py(xy[i].second)}, colour, 2,
                 cv::LINE_AA);
    }
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        const bool marked = i < s.highlight.size() && s.highlight[i];
        cv::circle(img, {px(s.x[i]), py(s.y[i])}, marked ? 7 : 4, colour, marked ? cv::FILLED : 2, cv::LINE_AA);
      }
    const int ly = top + 10 + 24 * static_cast<int>(k);
    cv::circle(img, {spec.width - right + 20, ly}, 5, colour, 2, cv::LINE_AA);
    text(img, s.name, {spec.width - right + 32, ly + 5}, 0.45);
  }
  text(img, spec.title, {left, 30}, 0.65, 2);
  text(img, spec.x_label, {area.x + area.width / 2 - 60, spec.height - 15}, 0.5);
  // The y label runs vertically: draw it on a strip and rotate.
  cv::Mat strip(30, area.height, CV_8UC3, cv::Scalar(255, 255, 255));
  text(strip, spec.y_label, {std::max(0, area.height / 2 - 60), 20}, 0.5);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo(img(cv::Rect(4, area.y, 30, area.height)));

  return encode_png(img);
}

std::string cd_diagram_png(const CdDiagramSpec& spec) {
  const std::size_t n = spec.methods.size();
  const std::size_t left_count = (n + 1) / 2;  // ranks drawn on the left
  const int axis_y = 95, axis_x0 = spec.width * 3 / 10 + 20, axis_x1 = spec.width * 7 / 10 - 20;
  const int bar_gap = 9, row_gap = 26;
  const int rows_top = axis_y + 30 + bar_gap * static_cast<int>(spec.bars.size());
  const int height = rows_top + row_gap * static_cast<int>(std::max<std::size_t>(left_count, 1)) + 50;
  cv::Mat img(height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& m : spec.methods)
    if (std::isfinite(m.position)) lo = std::min(lo, m.position), hi = std::max(hi, m.position);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  {
    const double r = hi - lo, scale = std::max(std::abs(lo), std::abs(hi));
    const double pad = r > 1e-9 * scale ? 0.08 * r : (scale > 0 ? 0.1 * scale : 1.0);
    lo = std::max(0.0, lo - pad);  // losses are never negative
    hi += pad;
  }
  const auto px = [&](double v) {
    if (!std::isfinite(v)) return axis_x1;
    return axis_x0 + static_cast<int>(std::lround((v - lo) / (hi - lo) * (axis_x1 - axis_x0)));
  };
  text(img, spec.title, {20, 30}, 0.6, 2);
  // Axis with ticks, better (smaller loss) on the left.
  cv::line(img, {axis_x0, axis_y}, {axis_x1, axis_y}, {40, 40, 40}, 2, cv::LINE_AA);
  const double step = tick_step(hi - lo, 5);
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-12 * step; t += step) {
    const int x = px(t);
    cv::line(img, {x, axis_y - 6}, {x, axis_y}, {40, 40, 40}, 1, cv::LINE_AA);
    const auto label = fmt::format("{:.4g}", std::abs(t) < 1e-12 * step ? 0.0 : t);
    int base = 0;
    const auto size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &base);
    text(img, label, {x - size.width / 2, axis_y - 10}, 0.42);
  }
  {
    int base = 0;
    const auto size = cv::getTextSize(spec.axis_label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base);
    text(img, spec.axis_label, {(axis_x0 + axis_x1) / 2 - size.width / 2, axis_y - 32}, 0.45, 1, {90, 90, 90});
  }
  if (spec.rope > 0 && std::isfinite(spec.rope) && spec.rope < 2 * (hi - lo)) {
    // The ROPE as a scale bar at the axis' left end: differences shorter
    // than it do not matter.
    int base = 0;
    const auto size = cv::getTextSize(spec.rope_label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &base);
    const int x0 = 26 + size.width;
    const int x1 = x0 + std::max(2, static_cast<int>(std::lround(spec.rope / (hi - lo) * (axis_x1 - axis_x0))));
    text(img, spec.rope_label, {20, axis_y + 5}, 0.42, 1, {40, 39, 214});
    cv::line(img, {x0, axis_y}, {x1, axis_y}, {40, 39, 214}, 3);
    cv::line(img, {x0, axis_y - 5}, {x0, axis_y + 5}, {40, 39, 214}, 1);
    cv::line(img, {x1, axis_y - 5}, {x1, axis_y + 5}, {40, 39, 214}, 1);
  }
  // Each method: a line from its place on the axis down to its row, then out to its label.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& m = spec.methods[i];
    const bool left = i < left_count;
    const std::size_t row = left ? i : n - 1 - i;
    const int y = rows_top + row_gap * static_cast<int>(row);
    const int x = px(m.position);
    const cv::Scalar colour = kPalette[i % std::size(kPalette)];
    cv::line(img, {x, axis_y}, {x, y}, colour, 1, cv::LINE_AA);
    const int end = left ? axis_x0 - 12 : axis_x1 + 12;
    cv::line(img, {x, y}, {end, y}, colour, 1, cv::LINE_AA);
    cv::circle(img, {x, axis_y}, 4, colour, cv::FILLED, cv::LINE_AA);
    const std::string label = fmt::format("{}. {}", i + 1, m.label);
    int base = 0;
    const auto size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &base);
    text(img, label, {left ? std::max(2, end - 6 - size.width) : end + 6, y + 5}, 0.42);
  }
  // Bars of methods the data does not separate.
  for (std::size_t k = 0; k < spec.bars.size(); ++k) {
    const auto [a, b] = spec.bars[k];
    if (a >= n || b >= n) continue;
    int x0 = px(spec.methods[a].position), x1 = x0;
    for (std::size_t i = a; i <= b; ++i) {
      x0 = std::min(x0, px(spec.methods[i].position));
      x1 = std::max(x1, px(spec.methods[i].position));
    }
    const int y = axis_y + 16 + bar_gap * static_cast<int>(k);
    cv::line(img, {x0 - 6, y}, {x1 + 6, y}, {20, 20, 20}, 4);
  }
  text(img, "bars: ranks the data does not tell apart; label: method, score, median time per sample", {20, height - 15},
       0.42, 1, {90, 90, 90});
  return encode_png(img);
}

}  // namespace tb
