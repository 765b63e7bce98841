// slerp_poses: the article's three-pose demo. Three poses, A (the identity), B (a half turn about
// y) and C (a half turn about z), are blended as slerp(slerp(A, B, s), C, t) over a 5 × 5 grid of
// s and t. slerp's endpoints are exact, so the grid's corners are A, B and C bit for bit; every
// blend is a unit quaternion to within a few ulp. Prints the blends as a table and draws each
// as a small box (with its body axes) on an SVG sheet.
//   slerp_poses [output.svg]      (default: slerp_poses.svg in the current directory)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <hamilton.hpp>
#include <hamilton/axis_angle.hpp>
#include <hamilton/interpolation.hpp>

#include "print.hpp"
#include "svg_space.hpp"

using hamilton::quaternion;
using hamilton::vec3;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double epsilon = std::numeric_limits<double>::epsilon();  // 2⁻⁵², the ulp of 1

// The bounds the checks hold to, in units of ε (measured values are printed).
constexpr double unit_bound = 4;   // | |q| − 1 | for every blend
constexpr double speed_bound = 4;  // slerp turns at constant speed: the angle from A along t = 0

constexpr std::size_t n = 5;                                  // grid points a side
constexpr std::array<double, n> steps{0, 0.25, 0.5, 0.75, 1};  // the values of s and of t

constexpr quaternion<double> A = quaternion<double>::identity();
constexpr quaternion<double> B = hamilton::from_axis_angle(vec3<double>{0, 1, 0}, pi);
constexpr quaternion<double> C = hamilton::from_axis_angle(vec3<double>{0, 0, 1}, pi);

using grid = std::array<std::array<quaternion<double>, n>, n>;  // [row t][column s]

/** The blend of the article: first A toward B by s, then that toward C by t. */
constexpr quaternion<double> blend(double s, double t) { return hamilton::slerp(hamilton::slerp(A, B, s), C, t); }

// The compiler proves the corners too (slerp is constexpr); main checks them again at run time.
static_assert(blend(0, 0) == A && blend(1, 0) == B && blend(0, 1) == C && blend(1, 1) == C,
              "slerp's endpoints are exact: the corners of the grid are A, B and C");

int failed_checks = 0;

void check(bool ok, const std::string& what) {
  std::printf("  check: %-72s %s\n", what.c_str(), ok ? "yes" : "NO");
  if (!ok) ++failed_checks;
}

/** w, x, y and z in columns of 24, each the shortest text that reads back as the same double. */
std::string format(const quaternion<double>& q, bool pad_last = false) {
  std::string s;
  for (double v : {q.w, q.x, q.y, q.z}) {
    if (!s.empty()) s.append(s.size() % 24 ? 24 - s.size() % 24 : 0, ' ');
    s.append(example::to_string(v));
  }
  if (pad_last) s.append(s.size() % 24 ? 24 - s.size() % 24 : 0, ' ');
  return s;
}

std::string short_number(double v) {
  char text[16];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The picture: one cell a blend, s across and t down.
void draw(const std::string& path, const grid& blends) {
  namespace svg = example::svg;
  const double cell = 150, left = 112, top = 136, width = left + n * cell + 26, height = top + n * cell + 104;
  svg::document sheet(width, height);
  const example::view eye = example::view::from(-58, 22);
  const vec3<double> size{2, 1, 0.5};
  const std::string axis_colors[] = {"#d62728", "#2ca02c", "#1f5fbf"};
  const std::string corner_color = "#b8570f";

  sheet.add(svg::text(width / 2, 34, "Blending three poses with slerp", "middle", "font-size=\"22\" font-weight=\"bold\""));
  sheet.add(svg::text(width / 2, 60,
                      "slerp(slerp(A, B, s), C, t):  A = identity,  B = \u03c0 about y,  C = \u03c0 about z", "middle",
                      "font-size=\"15\" fill=\"#333\""));

  // Column and row headings.
  for (std::size_t k = 0; k < n; ++k) {
    sheet.add(svg::text(left + (double(k) + 0.5) * cell, top - 12, "s = " + short_number(steps[k]), "middle",
                        "font-size=\"15\" font-weight=\"bold\" fill=\"#444\""));
    sheet.add(svg::text(left - 12, top + (double(k) + 0.5) * cell + 5, "t = " + short_number(steps[k]), "end",
                        "font-size=\"15\" font-weight=\"bold\" fill=\"#444\""));
  }
  sheet.add(svg::line({left + 10, top - 38}, {left + n * cell - 10, top - 38},
                      "stroke=\"#888\" stroke-width=\"1.2\" " + sheet.arrowhead("#888")));
  sheet.add(svg::text(left + 14, top - 44, "s: from A toward B", "start", "font-size=\"13\" fill=\"#666\""));
  sheet.add(svg::line({30, top + 10}, {30, top + n * cell - 10}, "stroke=\"#888\" stroke-width=\"1.2\" " + sheet.arrowhead("#888")));
  sheet.add(svg::text(22, top + 14, "t: toward C", "end",
                      "font-size=\"13\" fill=\"#666\" transform=\"rotate(-90 22 " + svg::num(top + 14) + ")\""));

  for (std::size_t row = 0; row < n; ++row)
    for (std::size_t column = 0; column < n; ++column) {
      const double x0 = left + double(column) * cell, y0 = top + double(row) * cell;
      const bool last = column == n - 1, first = column == 0;
      const char* name = row == 0 && first ? "A" : row == 0 && last ? "B" : row == n - 1 && (first || last) ? "C" : "";
      const bool corner = *name != '\0';
      sheet.add(svg::rect(x0 + 4, y0 + 4, cell - 8, cell - 8,
                          std::string("rx=\"8\" fill=\"") + (corner ? "#fdf1e6" : "#f6f7f9") + "\" stroke=\"" +
                              (corner ? corner_color : "#d5d9e0") + "\" stroke-width=\"" + (corner ? "2" : "1") + "\""));
      if (corner)
        sheet.add(svg::text(x0 + 16, y0 + 30, name, "start",
                            "font-size=\"20\" font-weight=\"bold\" fill=\"" + corner_color + "\""));

      // The box turned by the blend, and its body axes out of the +x, +y and +z faces.
      const quaternion<double>& q = blends[row][column];
      const example::space_frame frame{eye, {x0 + cell / 2, y0 + cell / 2 - 10}, 38};
      example::box b = example::box::centered(size);
      for (example::point& p : b.corners) p = hamilton::rotate(q, p);
      sheet.add(example::draw_box(frame, b, {"#c9d3e0", 1, "#3b4a5e", 1.4, false}));
      for (std::size_t a = 0; a < 3; ++a) {
        vec3<double> from{0, 0, 0};
        (a == 0 ? from.x : a == 1 ? from.y : from.z) = 0.5 * (a == 0 ? size.x : a == 1 ? size.y : size.z);
        const vec3<double> direction = from * (1 / hamilton::norm(from));
        sheet.add(example::draw_arrow(sheet, frame, hamilton::rotate(q, from), hamilton::rotate(q, from + direction * 0.6),
                                      axis_colors[a], 2.2, &b));
      }
      sheet.add(svg::text(x0 + cell / 2, y0 + cell - 12, "s = " + short_number(steps[column]) + ", t = " + short_number(steps[row]),
                          "middle", "font-size=\"12\" fill=\"#666\""));
    }

  // Legend: the body axes, and the reading of the corners.
  double x = left, y = top + n * cell + 34;
  const char* axis_names[] = {"body x", "body y", "body z"};
  for (std::size_t a = 0; a < 3; ++a, x += 120) {
    sheet.add(svg::line({x, y - 5}, {x + 30, y - 5}, "stroke=\"" + axis_colors[a] + "\" stroke-width=\"2.2\" " + sheet.arrowhead(axis_colors[a])));
    sheet.add(svg::text(x + 38, y, axis_names[a], "start", "font-size=\"14\""));
  }
  sheet.add(svg::text(x, y, "(hidden parts dashed)", "start", "font-size=\"14\" fill=\"#666\""));
  sheet.add(svg::text(left, y + 26,
                      "The corners are A, B and C exactly: slerp(p, q, 0) = p and slerp(p, q, 1) = q, so the row t = 1 is C.",
                      "start", "font-size=\"14\""));
  sheet.add(svg::text(left, y + 48, "Each box is the 2 \u00d7 1 \u00d7 0.5 box turned by its blend q: every corner v goes to rotate(q, v).",
                      "start", "font-size=\"14\""));
  sheet.add(example::draw_axes_key(sheet, eye, {width - 64, y + 22}, 28));

  if (!sheet.write(path)) {
    std::fprintf(stderr, "slerp_poses: cannot write %s\n", path.c_str());
    ++failed_checks;
    return;
  }
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "slerp_poses.svg";

  std::printf("Three poses and their blends slerp(slerp(A, B, s), C, t)\n");
  std::printf("                                        %-24s%-24s%-24s%s\n", "w", "x", "y", "z");
  std::printf("  A = identity                          %s\n", format(A).c_str());
  std::printf("  B = from_axis_angle((0, 1, 0), pi)    %s\n", format(B).c_str());
  std::printf("  C = from_axis_angle((0, 0, 1), pi)    %s\n", format(C).c_str());
  std::printf("  (cos(pi/2) in double is 6.1e-17, not 0: pi is rounded)\n\n");

  grid blends{};
  double worst_unit = 0;
  std::printf("     s     t   %-24s%-24s%-24s%-24s| |q| - 1 | / eps\n", "w", "x", "y", "z");
  for (std::size_t row = 0; row < n; ++row)
    for (std::size_t column = 0; column < n; ++column) {
      const quaternion<double> q = blends[row][column] = blend(steps[column], steps[row]);
      const double unit_error = std::fabs(hamilton::norm(q) - 1) / epsilon;
      worst_unit = std::max(worst_unit, unit_error);
      std::printf("  %4.2f  %4.2f   %s%.2g\n", steps[column], steps[row], format(q, true).c_str(), unit_error);
    }
  std::printf("\n");

  check(blends[0][0] == A, "s = 0, t = 0 is A, exactly");
  check(blends[0][n - 1] == B, "s = 1, t = 0 is B, exactly");
  check(blends[n - 1][0] == C && blends[n - 1][n - 1] == C, "s = 0, t = 1 and s = 1, t = 1 are C, exactly");
  bool row_is_c = true;
  for (std::size_t column = 0; column < n; ++column) row_is_c = row_is_c && blends[n - 1][column] == C;
  check(row_is_c, "the whole row t = 1 is C, exactly");
  char what[160];
  std::snprintf(what, sizeof what, "every blend is a unit quaternion: | |q| - 1 | <= %g eps (worst: %.2g eps)", unit_bound, worst_unit);
  check(worst_unit <= unit_bound, what);
  // Constant speed: along t = 0 the blend is s of the way from A to B, an angle of s pi.
  double worst_speed = 0;
  for (std::size_t column = 0; column < n; ++column)
    worst_speed = std::max(worst_speed, std::fabs(hamilton::angular_distance(A, blends[0][column]) - steps[column] * pi) / epsilon);
  std::snprintf(what, sizeof what, "constant speed: angular_distance(A, blend(s, 0)) = s pi within %g eps (worst: %.2g)",
                speed_bound, worst_speed);
  check(worst_speed <= speed_bound, what);

  draw(path, blends);
  if (failed_checks != 0) {
    std::printf("\n%d check(s) FAILED\n", failed_checks);
    return 1;
  }
  std::printf("\nall checks hold\n");
  return 0;
}
