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

}  // namespace tb
