// rotate_box: the article's box demo. The eight corners of a 2 × 1 × 0.5 box are turned by 60°
// about the axis (1, 1, 0) with q = from_axis_angle(axis, 60°) and rotate(q, v) = q v q̄. A rotation
// keeps every length; in double it keeps them to within a few ulp, which is checked here.
// Prints the corners before and after and draws both boxes as an SVG.
//   rotate_box [output.svg]      (default: rotate_box.svg in the current directory)

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <hamilton.hpp>
#include <hamilton/axis_angle.hpp>

#include "print.hpp"
#include "svg_space.hpp"

using hamilton::quaternion;
using hamilton::vec3;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double epsilon = std::numeric_limits<double>::epsilon();  // ε = 2⁻⁵², the ulp of 1

// The demo: the box, centred at the origin, and the rotation.
constexpr vec3<double> size{2, 1, 0.5};
constexpr vec3<double> axis{1, 1, 0};
constexpr double angle = pi / 3;

// The bounds the checks hold to, as relative errors in units of ε (measured values are printed).
constexpr double unit_bound = 2;    // |q| − 1
constexpr double axis_bound = 4;    // to_axis_angle(q) against the axis and angle it was made from
constexpr double length_bound = 4;  // each edge, and each corner's distance from 0
constexpr double matrix_bound = 4;  // rotate(q, v) against to_matrix(q) v, relative to |v|

using corners = std::array<vec3<double>, 8>;

constexpr corners box_corners() {
  corners c{};
  for (int k = 0; k < 8; ++k)
    c[std::size_t(k)] = {(k & 1 ? 0.5 : -0.5) * size.x, (k & 2 ? 0.5 : -0.5) * size.y, (k & 4 ? 0.5 : -0.5) * size.z};
  return c;
}

constexpr corners rotated(const quaternion<double>& q, const corners& before) {
  corners after{};
  for (std::size_t k = 0; k < 8; ++k) after[k] = hamilton::rotate(q, before[k]);
  return after;
}

// The same rotation computed by the compiler: hamilton's sin and cos are constexpr.
constexpr corners after_at_compile_time = rotated(hamilton::from_axis_angle(axis, angle), box_corners());

double length(const vec3<double>& v) { return hamilton::norm(v); }
double largest(const vec3<double>& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

int failed_checks = 0;

void check(bool ok, const std::string& what) {
  std::printf("  check: %-72s %s\n", what.c_str(), ok ? "yes" : "NO");
  if (!ok) ++failed_checks;
}

std::string format(const vec3<double>& v) {
  char text[80];
  std::snprintf(text, sizeof text, "(%9.6f, %9.6f, %9.6f)", v.x, v.y, v.z);
  return text;
}

// The picture
void draw(const std::string& path, const corners& before, const corners& after) {
  namespace svg = example::svg;
  const double width = 760, height = 640;
  svg::document picture(width, height);
  const example::space_frame frame{example::view::from(-110, 25), {width / 2, 304}, 165};
  const example::box old_box{before}, new_box{after};
  const vec3<double> u = hamilton::normalize(axis);
  const std::string before_color = "#8c8c8c", after_color = "#1f4fa0", axis_color = "#d2561c", path_color = "#c28a00";

  picture.add(svg::text(width / 2, 34, "A box turned 60\u00b0 about the axis (1, 1, 0)", "middle",
                        "font-size=\"22\" font-weight=\"bold\""));
  picture.add(svg::text(width / 2, 60, "q = from_axis_angle((1, 1, 0), \u03c0/3);  each corner v goes to rotate(q, v) = q v q\u0305",
                        "middle", "font-size=\"15\" fill=\"#333\""));

  // Before (faint), after (bold, shaded), the path of each corner, the axis.
  picture.add(example::draw_wireframe(frame, old_box,
                                      "stroke=\"" + before_color + "\" stroke-width=\"1.3\" stroke-dasharray=\"6 3\""));
  picture.add(example::draw_box(frame, new_box, {"#9dbbe6", 0.82, after_color, 2.6, true}));
  std::size_t longest = 0;  // the corner whose path is longest on the page gets the angle
  const auto page_length = [&](std::size_t k) {
    const example::svg::pixel a = frame(before[k]), b = frame(after[k]);
    return std::hypot(a.x - b.x, a.y - b.y);
  };
  for (std::size_t k = 0; k < 8; ++k) {
    if (page_length(k) > page_length(longest)) longest = k;
    std::vector<example::point> arc;
    for (int step = 0; step <= 30; ++step)
      arc.push_back(hamilton::rotate(hamilton::from_axis_angle(axis, angle * step / 30), before[k]));
    picture.add(example::draw_curve(picture, frame, arc, path_color, 1.3, true, &new_box));
  }
  picture.add(example::draw_arrow(picture, frame, u * -1.6, u * 1.75, axis_color, 2.6, &new_box));

  // Labels, placed clear of the corners and of each other: the axis, the angle, the corners.
  svg::label_placer labels;
  for (std::size_t k = 0; k < 8; ++k) labels.avoid(frame(before[k])), labels.avoid(frame(after[k]));
  const svg::pixel o = frame({0, 0, 0});
  const auto label = [&](const example::point& at, const std::string& text, const std::string& color, double size,
                         double distance) {
    const svg::pixel p = frame(at);
    const svg::pixel spot = labels.place(p, text, size, distance, p.x - o.x, p.y - o.y);
    picture.add(svg::text(spot.x, spot.y, text, "middle",
                          svg::halo("font-size=\"" + svg::num(size) + "\" font-weight=\"bold\" fill=\"" + color + "\"")));
  };
  label(u * 1.75, "axis (1, 1, 0)", axis_color, 16, 8);
  label(hamilton::rotate(hamilton::from_axis_angle(axis, angle / 2), before[longest]), "60\u00b0", path_color, 15, 6);
  for (std::size_t k = 0; k < 8; ++k) label(after[k], std::to_string(k) + "\u2032", after_color, 13, 5);
  for (std::size_t k = 0; k < 8; ++k) label(before[k], std::to_string(k), before_color, 13, 5);

  // Legend and key.
  double y = height - 86;
  const auto entry = [&](const std::string& attributes, const std::string& text) {
    picture.add(svg::line({30, y - 5}, {64, y - 5}, attributes));
    picture.add(svg::text(74, y, text, "start", "font-size=\"14\""));
    y += 22;
  };
  entry("stroke=\"" + before_color + "\" stroke-width=\"1.3\" stroke-dasharray=\"6 3\"",
        "before: corners 0\u20137, 2 \u00d7 1 \u00d7 0.5, centred at 0");
  entry("stroke=\"" + after_color + "\" stroke-width=\"2.6\"", "after: corners 0\u2032\u20137\u2032 (hidden edges dashed)");
  entry("stroke=\"" + path_color + "\" stroke-width=\"1.3\" " + picture.arrowhead(path_color),
        "the path of each corner: a 60\u00b0 arc about the axis");
  entry("stroke=\"" + axis_color + "\" stroke-width=\"2.6\" " + picture.arrowhead(axis_color),
        "the axis, through 0 and pointing away: seen from its tip, the turn is counterclockwise");
  picture.add(example::draw_axes_key(picture, frame.eye, {width - 64, height - 56}, 32));

  if (!picture.write(path)) {
    std::fprintf(stderr, "rotate_box: cannot write %s\n", path.c_str());
    ++failed_checks;
    return;
  }
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "rotate_box.svg";

  // At run time: the angle goes through a volatile, so the compiler cannot fold the calls.
  volatile double runtime_angle = angle;
  const quaternion<double> q = hamilton::from_axis_angle(axis, double(runtime_angle));
  const corners before = box_corners();
  const corners after = rotated(q, before);

  std::printf("A 2 x 1 x 0.5 box centred at 0, turned by 60 degrees about the axis (1, 1, 0)\n");
  using example::to_string;
  std::printf("  q = from_axis_angle((1, 1, 0), pi/3) = cos 30 deg + (i + j)/sqrt2 sin 30 deg\n");
  std::printf("    = %s\n", to_string(q).c_str());
  std::printf("    (the exact values, rounded: cos 30 deg = %s, sin 30 deg / sqrt2 = %s)\n",
              to_string(hamilton::math::sqrt(3.0) / 2).c_str(), to_string(0.5 / hamilton::math::sqrt(2.0)).c_str());
  const double unit_error = std::fabs(hamilton::norm(q) - 1) / epsilon;
  const hamilton::axis_angle<double> back = hamilton::to_axis_angle(q);
  const double axis_error = length(back.axis - hamilton::normalize(axis)) / epsilon;
  const double angle_error = std::fabs(back.angle - angle) / (angle * epsilon);
  std::printf("  to_axis_angle(q): axis %s, angle %s deg\n", to_string(back.axis).c_str(),
              to_string(back.angle * 180 / pi).c_str());
  char what[160];
  std::snprintf(what, sizeof what, "|q| = 1 within %g eps (measured %.2g)", unit_bound, unit_error);
  check(unit_error <= unit_bound, what);
  std::snprintf(what, sizeof what, "to_axis_angle(q) gives back the axis and 60 deg within %g eps (%.2g, %.2g)",
                axis_bound, axis_error, angle_error);
  check(axis_error <= axis_bound && angle_error <= axis_bound, what);

  std::printf("\n  corner  before                            after = rotate(q, before)\n");
  for (std::size_t k = 0; k < 8; ++k)
    std::printf("  %zu       %s   %s\n", k, format(before[k]).c_str(), format(after[k]).c_str());

  // Lengths: the twelve edges, and each corner's distance from the origin, which the axis passes through.
  double worst_edge = 0, worst_radius = 0, worst_matrix = 0;
  std::printf("\n  edge    length before   length after            difference\n");
  for (const std::array<int, 2>& e : example::box::edges()) {
    const std::size_t a = std::size_t(e[0]), b = std::size_t(e[1]);
    const double l0 = length(before[b] - before[a]), l1 = length(after[b] - after[a]);
    worst_edge = std::max(worst_edge, std::fabs(l1 - l0) / (l0 * epsilon));
    std::printf("  %zu-%zu     %-15.17g %-23.17g %+.3g\n", a, b, l0, l1, l1 - l0);
  }
  const hamilton::mat3<double> m = hamilton::to_matrix(q);
  for (std::size_t k = 0; k < 8; ++k) {
    worst_radius = std::max(worst_radius, std::fabs(length(after[k]) - length(before[k])) / (length(before[k]) * epsilon));
    worst_matrix = std::max(worst_matrix, largest(m * before[k] - after[k]) / (length(before[k]) * epsilon));
  }
  std::printf("\n");
  std::snprintf(what, sizeof what, "every edge keeps its length within %g eps, relative (worst: %.2g)", length_bound, worst_edge);
  check(worst_edge <= length_bound, what);
  std::snprintf(what, sizeof what, "every corner keeps its distance from 0 within %g eps (worst: %.2g)", length_bound, worst_radius);
  check(worst_radius <= length_bound, what);
  std::snprintf(what, sizeof what, "to_matrix(q) v == rotate(q, v) within %g eps |v| (worst: %.2g)", matrix_bound, worst_matrix);
  check(worst_matrix <= matrix_bound, what);
  bool same = true;
  for (std::size_t k = 0; k < 8; ++k)
    same = same && same_bits(after[k].x, after_at_compile_time[k].x) && same_bits(after[k].y, after_at_compile_time[k].y) &&
           same_bits(after[k].z, after_at_compile_time[k].z);
  check(same, "the corners computed by the compiler have the same bits");

  draw(path, before, after);
  if (failed_checks != 0) {
    std::printf("\n%d check(s) FAILED\n", failed_checks);
    return 1;
  }
  std::printf("\nall checks hold\n");
  return 0;
}
