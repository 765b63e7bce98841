// examples/common/svg_space.hpp: SVG drawings of space in an orthographic (parallel) projection:
// boxes with shaded faces and dashed hidden edges, and arrows and curves that are dashed where a
// box hides them. Example code, not part of hamilton: it uses <cmath>, <string> and <vector>.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <hamilton/vector.hpp>

#include "svg.hpp"

namespace example {

using point = hamilton::vec3<double>;

/** The directions of an orthographic view: screen right, screen up, and toward the viewer
 *  (right × up = toward, so that the picture is right-handed). */
struct view {
  point right, up, toward;

  /** Looking at the origin from the azimuth (degrees from +x toward +y) and the elevation
   *  (degrees above the xy plane), with z up on the screen. */
  static view from(double azimuth, double elevation) {
    const double a = azimuth * 3.14159265358979323846 / 180, e = elevation * 3.14159265358979323846 / 180;
    const point toward{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
    const point right{-std::sin(a), std::cos(a), 0};
    return {right, cross(toward, right), toward};
  }
};

/** A view placed on the page: the origin of space at `center`, `scale` pixels a unit. */
struct space_frame {
  view eye;
  svg::pixel center;
  double scale;

  svg::pixel operator()(const point& p) const {
    return {center.x + scale * dot(p, eye.right), center.y - scale * dot(p, eye.up)};
  }
};

/** A box as its eight corners; corner k is on the +x face when bit 0 of k is set, on the +y face
 *  for bit 1 and on the +z face for bit 2, so corner 0 is (−, −, −) and corner 7 is (+, +, +). */
struct box {
  std::array<point, 8> corners;

  /** The box of the given edge lengths, centred at the origin, edges along the axes. */
  static box centered(const point& size) {
    box b{};
    for (int k = 0; k < 8; ++k)
      b.corners[std::size_t(k)] = {(k & 1 ? 0.5 : -0.5) * size.x, (k & 2 ? 0.5 : -0.5) * size.y,
                                   (k & 4 ? 0.5 : -0.5) * size.z};
    return b;
  }

  /** The twelve edges as pairs of corners that differ in one bit. */
  static constexpr std::array<std::array<int, 2>, 12> edges() {
    std::array<std::array<int, 2>, 12> e{};
    std::size_t n = 0;
    for (int k = 0; k < 8; ++k)
      for (int bit = 1; bit < 8; bit <<= 1)
        if (!(k & bit)) e[n++] = {k, k | bit};
    return e;
  }

  /** Face f = 2 axis + side (side 1 is the + face), as four corners in order around it. */
  static constexpr std::array<int, 4> face(int f) {
    const int axis = f / 2, bit = 1 << axis, p = 1 << (axis + 1) % 3, q = 1 << (axis + 2) % 3;
    const int base = f % 2 ? bit : 0;
    return {base, base | p, base | p | q, base | q};
  }

  point center() const {
    point c{0, 0, 0};
    for (const point& p : corners) c += p;
    return c * 0.125;
  }
  point face_center(int f) const {
    point c{0, 0, 0};
    for (int k : face(f)) c += corners[std::size_t(k)];
    return c * 0.25;
  }
  /** The outward normal of face f (not of unit length). */
  point outward(int f) const { return face_center(f) - center(); }
};

namespace detail {
inline double length(const point& p) { return std::sqrt(dot(p, p)); }

// "#rrggbb" with each channel scaled by `shade` toward black (below 1) or white (above 1).
inline std::string shaded(const std::string& color, double shade) {
  char out[8] = "#";
  for (int c = 0; c < 3; ++c) {
    const double v = double(std::strtol(color.substr(std::size_t(1 + 2 * c), 2).c_str(), nullptr, 16));
    const double s = shade <= 1 ? v * shade : v + (255 - v) * (shade - 1);
    std::snprintf(out + 1 + 2 * c, 3, "%02x", int(std::lround(std::clamp(s, 0.0, 255.0))));
  }
  return out;
}
}  // namespace detail

/** Whether face f of the box is turned toward the viewer. */
inline bool faces_viewer(const space_frame& frame, const box& b, int f) { return dot(b.outward(f), frame.eye.toward) > 0; }

/** Whether the box hides the point p: the ray from p toward the viewer passes through the box's
 *  inside (clipped against the six face planes). A point on a face turned away is hidden. */
inline bool hides(const space_frame& frame, const box& b, const point& p) {
  const double tiny = 1e-9 * (1 + detail::length(b.corners[7] - b.corners[0]));
  double enter = tiny, leave = 1e300;
  for (int f = 0; f < 6; ++f) {
    const point n = b.outward(f);
    const double height = dot(n, p - b.face_center(f)) / detail::length(n), rate = dot(n, frame.eye.toward) / detail::length(n);
    if (std::fabs(rate) < 1e-12) {
      if (height > -tiny) return false;  // running parallel to the face, outside it
    } else if (rate > 0) {
      leave = std::min(leave, -height / rate);
    } else {
      enter = std::max(enter, -height / rate);
    }
  }
  return enter < leave - tiny;
}

/** How a box is drawn. */
struct box_look {
  std::string fill;           // face colour "#rrggbb", shaded by a light from the upper left; "" for no faces
  double fill_opacity = 1;
  std::string edge = "#222";  // edge colour
  double width = 2;           // edge width in pixels; hidden edges are dashed and thinner
  bool show_hidden = true;
};

/** The box: faces turned toward the viewer (shaded), then hidden edges dashed, then the rest. */
inline std::string draw_box(const space_frame& frame, const box& b, const box_look& look) {
  std::string s = "<g stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  if (!look.fill.empty()) {
    const point light = normalize(frame.eye.right * -0.45 + frame.eye.up * 0.75 + frame.eye.toward * 0.6);
    for (int f = 0; f < 6; ++f) {
      if (!faces_viewer(frame, b, f)) continue;
      const double lit = std::max(0.0, dot(normalize(b.outward(f)), light));
      std::vector<svg::pixel> corners;
      for (int k : box::face(f)) corners.push_back(frame(b.corners[std::size_t(k)]));
      s += svg::path(corners, true, "fill=\"" + detail::shaded(look.fill, 0.72 + 0.6 * lit) + "\" fill-opacity=\"" +
                                        svg::num(look.fill_opacity) + "\" stroke=\"none\"");
    }
  }
  // An edge is hidden when both faces that meet at it are turned away.
  const auto hidden = [&](const std::array<int, 2>& e) {
    const int along = e[0] ^ e[1];
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (bit == along) continue;
      const int axis = bit == 1 ? 0 : bit == 2 ? 1 : 2;
      if (faces_viewer(frame, b, 2 * axis + ((e[0] & bit) ? 1 : 0))) return false;
    }
    return true;
  };
  for (int pass = 0; pass < 2; ++pass)
    for (const std::array<int, 2>& e : box::edges()) {
      if (hidden(e) != (pass == 0)) continue;
      if (pass == 0 && !look.show_hidden) continue;
      const std::string width = svg::num(pass == 0 ? std::max(1.0, look.width * 0.5) : look.width);
      s += svg::line(frame(b.corners[std::size_t(e[0])]), frame(b.corners[std::size_t(e[1])]),
                     "stroke=\"" + look.edge + "\" stroke-width=\"" + width + "\"" +
                         (pass == 0 ? " stroke-dasharray=\"5 4\" stroke-opacity=\"0.6\"" : ""));
    }
  return s + "</g>\n";
}

/** All twelve edges of the box with the same attributes (a faint outline). */
inline std::string draw_wireframe(const space_frame& frame, const box& b, const std::string& attributes) {
  std::string s = "<g stroke-linecap=\"round\">\n";
  for (const std::array<int, 2>& e : box::edges())
    s += svg::line(frame(b.corners[std::size_t(e[0])]), frame(b.corners[std::size_t(e[1])]), attributes);
  return s + "</g>\n";
}

/** A curve through the points of space, solid where it is seen and dashed where `occluder` (if
 *  any) hides it, with an arrowhead at the end when `arrow` is set. */
inline std::string draw_curve(svg::document& document, const space_frame& frame, const std::vector<point>& points,
                              const std::string& color, double width, bool arrow, const box* occluder = nullptr) {
  // Split into pieces of about 3 pixels, each seen or hidden as its middle is; runs of equal ones.
  struct run {
    bool hidden;
    std::vector<svg::pixel> pixels;
  };
  std::vector<run> runs;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const point a = points[k], d = points[k + 1] - a;
    const int pieces = std::max(1, int(detail::length(d) * frame.scale / 3));
    for (int m = 0; m < pieces; ++m) {
      const point from = a + d * (double(m) / pieces), to = a + d * (double(m + 1) / pieces);
      const bool hidden = occluder && hides(frame, *occluder, (from + to) * 0.5);
      if (runs.empty() || runs.back().hidden != hidden) runs.push_back({hidden, {frame(from)}});
      runs.back().pixels.push_back(frame(to));
    }
  }
  std::string s;
  const std::string stroke = "fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + svg::num(width) +
                             "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::string attributes = stroke;
    if (runs[r].hidden) attributes += " stroke-dasharray=\"5 4\" stroke-opacity=\"0.55\"";
    if (arrow && r + 1 == runs.size()) attributes.append(" ").append(document.arrowhead(color));
    s += svg::path(runs[r].pixels, false, attributes);
  }
  return s;
}

/** A straight arrow from a to b (see draw_curve). */
inline std::string draw_arrow(svg::document& document, const space_frame& frame, const point& a, const point& b,
                              const std::string& color, double width, const box* occluder = nullptr) {
  return draw_curve(document, frame, {a, b}, color, width, true, occluder);
}

/** A key to the view's directions: arrows along x, y and z from `origin` (pixels), labelled. */
inline std::string draw_axes_key(svg::document& document, const view& eye, svg::pixel origin, double length) {
  const space_frame frame{eye, origin, length};
  const std::array<point, 3> axes{point{1, 0, 0}, point{0, 1, 0}, point{0, 0, 1}};
  const char* names[] = {"x", "y", "z"};
  std::string s;
  for (std::size_t a = 0; a < 3; ++a) {
    s += draw_arrow(document, frame, {0, 0, 0}, axes[a], "#555", 1.5);
    const svg::pixel tip = frame(axes[a] * 1.28);
    s += svg::text(tip.x, tip.y + 5, names[a], "middle", "font-size=\"14\" fill=\"#555\" font-style=\"italic\"");
  }
  return s;
}

}  // namespace example
