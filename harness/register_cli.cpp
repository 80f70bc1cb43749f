#include "harness/register_cli.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "datasets/views.hpp"
#include "datasets/write.hpp"
#include "harness/plots.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/view_alignment.hpp"
#include "methods/stage/reg/icp.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;

// Blue (low) -> green -> red (high), BGR.
cv::Scalar height_colour(double f) {
  f = std::clamp(f, 0.0, 1.0);
  const double r = std::clamp(2.0 * f - 0.5, 0.0, 1.0), g = 1.0 - std::abs(2.0 * f - 1.0) * 0.7,
               b = std::clamp(1.5 - 2.0 * f, 0.0, 1.0);
  return {255 * b, 255 * g, 255 * r};
}

std::vector<Eigen::Isometry3d> poses_of(const std::vector<ScanView>& views) {
  std::vector<Eigen::Isometry3d> p;
  for (const auto& v : views) p.push_back(v.reported_pose);
  return p;
}

std::string alignment_text(const std::vector<PairAlignment>& a) {
  if (a.empty()) return "no pairs";
  double rms2 = 0.0, overlap = 0.0, worst = 0.0;
  for (const auto& p : a) rms2 += p.rms * p.rms, overlap += p.overlap, worst = std::max(worst, p.rms);
  const auto n = static_cast<double>(a.size());
  return fmt::format("RMS {:.5f} m (worst pair {:.5f} m), {:.1f} % of points paired", std::sqrt(rms2 / n), worst,
                     100.0 * overlap / n);
}

}  // namespace

void add_register_setting(RegisterOptions& options, const std::string& text) {
  const auto eq = text.find('=');
  const auto dot = eq == std::string::npos ? std::string::npos : text.rfind('.', eq);
  if (eq == std::string::npos || dot == std::string::npos || dot == 0)
    fail_usage(fmt::format("register: --set '{}': expected STAGE.KEY=VALUE, e.g. reg.icp.max_correspondence=0.03",
                           text));
  options.settings[text.substr(0, dot)][text.substr(dot + 1, eq - dot - 1)] = text.substr(eq + 1);
}

RegisterSummary register_views(const RegisterOptions& o) {
  if (o.views.empty()) fail_usage("register: --views is required");
  if (o.out.empty()) fail_usage("register: --out is required");
  for (const auto& [id, s] : o.settings)
    if (id != "reg.turntable" && id != "reg.turntable_axis" && id != "reg.icp")
      fail_usage(fmt::format("register: --set for stage '{}': the stages are reg.turntable, reg.turntable_axis, "
                             "reg.icp",
                             id));
  Sample sample;
  sample.id = fs::absolute(o.views).lexically_normal().filename().string();
  sample.level = Level::Plant;
  sample.views = read_views(o.views);
  sample.source_path = o.views.string();

  std::vector<std::string> stages{o.estimate_axis ? "reg.turntable_axis" : "reg.turntable"};
  if (o.icp) stages.push_back("reg.icp");
  RegisterSummary sum;
  sum.views = sample.views.size();
  std::string& text = sum.text;
  // The region consecutive views are compared in: reg.icp's (or the axis
  // stage's) ICP region, as set.
  TurntableRegion region = MultiViewIcpOptions{}.region();
  const auto& icp_set = o.settings.count("reg.icp") ? o.settings.at("reg.icp") : Settings{};
  const auto number = [&](const char* key, double fallback) {
    const auto it = icp_set.find(key);
    if (it == icp_set.end()) return fallback;
    double v = 0.0;
    if (!parse_double(trim(it->second), v) || !std::isfinite(v))
      fail_usage(fmt::format("register: --set reg.icp.{}={}: not a finite number", key, it->second));
    return v;
  };
  region.radius = number("icp_radius", region.radius);
  region.z_min = number("icp_z_min", region.z_min);
  region.z_max = number("icp_z_max", region.z_max);
  const auto align = [&](const char* when) {
    text += fmt::format("consecutive views {}: {}\n", when,
                        alignment_text(consecutive_alignment(sample.views, poses_of(sample.views), region,
                                                             o.alignment_distance)));
  };
  align("as reported");
  for (const auto& id : stages) {
    StageCall call;
    if (auto it = o.settings.find(id); it != o.settings.end()) call.settings = it->second;
    const StageReport r = apply_stage(builtin_stages().get(id), sample, call);
    for (const auto& n : r.notes) text += n + "\n";
    align(fmt::format("after {}", id).c_str());
  }
  sum.points = sample.cloud.size();
  if (sample.cloud.empty()) fail_input(fmt::format("register: {}: the merged cloud is empty", o.views.string()));
  sum.z_min = std::numeric_limits<double>::infinity();
  sum.z_max = -sum.z_min;
  for (const auto& p : sample.cloud.points) sum.z_min = std::min(sum.z_min, p.z()), sum.z_max = std::max(sum.z_max, p.z());
  write_ply(o.out, sample.cloud, Precision::Float,
            fmt::format("traitbench register {}: {}", o.views.string(), fmt::join(stages, " + ")));
  text += fmt::format("wrote {}: {} views, {} points, z from {:.4f} to {:.4f} m (turntable frame)\n", o.out.string(),
                      sum.views, sum.points, sum.z_min, sum.z_max);
  if (!o.picture.empty()) {
    write_file_atomic(o.picture, cloud_picture_png(sample.cloud, fmt::format("{}: {} ({} views, {} points)", sample.id,
                                                                             fmt::join(stages, " + "), sum.views,
                                                                             sum.points)));
    text += fmt::format("wrote {}\n", o.picture.string());
  }
  return sum;
}

std::string cloud_picture_png(const PointCloud& cloud, const std::string& title, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  if (cloud.empty()) return encode_png_bgr(image.data, image.cols, image.rows, image.step[0]);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int panel = width / 2, top = 50, margin = 30;
  // One scale for both panels, so that they can be compared.
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z(), 1e-6});
  const double scale = std::min(panel - 2.0 * margin, height - top - 2.0 * margin) / span;
  const double zspan = std::max(hi.z() - lo.z(), 1e-9);
  struct Dot {
    double depth;
    cv::Point px;
    cv::Scalar colour;
  };
  const auto draw = [&](int x0, auto project, auto depth) {
    std::vector<Dot> dots;
    dots.reserve(cloud.size());
    for (const auto& p : cloud.points) {
      const Eigen::Vector2d uv = project(p);
      dots.push_back({depth(p), cv::Point(x0 + margin + static_cast<int>(uv.x() * scale),
                                          height - margin - static_cast<int>(uv.y() * scale)),
                      height_colour((p.z() - lo.z()) / zspan)});
    }
    // Far to near, so that near points cover far ones.
    std::stable_sort(dots.begin(), dots.end(), [](const Dot& a, const Dot& b) { return a.depth > b.depth; });
    for (const auto& d : dots) image.at<cv::Vec3b>(std::clamp(d.px.y, 0, height - 1), std::clamp(d.px.x, 0, width - 1)) =
        cv::Vec3b(cv::saturate_cast<uchar>(d.colour[0]), cv::saturate_cast<uchar>(d.colour[1]),
                  cv::saturate_cast<uchar>(d.colour[2]));
  };
  // Side: x right, z up, seen from -y (near = small y).
  draw(0, [&](const Vec3& p) { return Eigen::Vector2d(p.x() - lo.x(), p.z() - lo.z()); },
       [&](const Vec3& p) { return p.y(); });
  // Top: x right, y up, seen from above (near = large z).
  draw(panel, [&](const Vec3& p) { return Eigen::Vector2d(p.x() - lo.x(), p.y() - lo.y()); },
       [&](const Vec3& p) { return -p.z(); });
  cv::line(image, {panel, top}, {panel, height}, cv::Scalar(200, 200, 200), 1);
  // A 10 cm scale bar in each panel.
  for (int x0 : {0, panel}) {
    const int len = static_cast<int>(0.1 * scale);
    cv::line(image, {x0 + margin, height - 12}, {x0 + margin + len, height - 12}, cv::Scalar(0, 0, 0), 2);
    cv::putText(image, "10 cm", {x0 + margin + len + 6, height - 7}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(image, title, {12, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  cv::putText(image, fmt::format("side (x-z), z {:.3f} to {:.3f} m", lo.z(), hi.z()), {12, 44},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  cv::putText(image, "top (x-y)", {panel + 12, 44}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 60), 1,
              cv::LINE_AA);
  return encode_png_bgr(image.data, image.cols, image.rows, image.step[0]);
}

}  // namespace tb
