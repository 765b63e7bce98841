// examples/common/svg_plane.hpp: an SVG drawing of the complex plane (axes, unit circle) with
// any number of series of points, each point labelled and each step drawn as an arrow.
// Example code, not part of hamilton: it uses <string>, <vector> and <fstream>.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "svg.hpp"

namespace example {

/** A point of the plane, re + im i, with the text written beside it. */
struct plane_point {
  double re, im;
  std::string label;
};

/** How a step from one point to the next is drawn. */
enum class step_style {
  arc,    // an arc about the origin (a multiplication by a unit complex number), a chord otherwise
  chord,  // a straight arrow
};

/** One series: points in order, consecutive ones joined by an arrow. A point that repeats an
 *  earlier one (1 after i⁴) gets no second dot; its label is added to the first one's. */
struct plane_series {
  std::string name;                 // legend text
  std::string color;                // an SVG colour: "#1f77b4"
  std::vector<plane_point> points;
  std::vector<std::string> steps;   // optional: text on each arrow, e.g. "× i"
  step_style style = step_style::arc;
  double arc_scale = 1.0;           // arcs run at this fraction of the points' radius: a second
                                    // series on the same circle takes another (0.8) to stay apart
  double label_distance = 12;       // pixels from the dot, outwards; negative puts labels inside
  double label_turn = 30;           // degrees the label is turned counter-clockwise off the radius
  double label_size = 18;           // font size of the labels
  double dot_radius = 5;            // a smaller dot shows over another series' dot at the same point
};

/** The complex plane from −extent to extent on both axes, drawn `size` pixels square. */
class plane_plot {
 public:
  explicit plane_plot(std::string title, double extent = 1.5, int size = 640)
      : title_(std::move(title)), extent_(extent), size_(size) {}

  void add(plane_series series) { series_.push_back(std::move(series)); }
  /** A second, smaller line under the title. */
  void subtitle(std::string text) { subtitle_ = std::move(text); }

  /** The whole SVG document: a title band above the square plot, the legend in a band below. */
  std::string svg() const {
    const double header = header_height();
    const std::string width = num(size_), height = num(size_ + header + 16 + 22 * double(series_.size()));
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + width + "\" height=\"" + height +
           "\" viewBox=\"0 0 " + width + " " + height + "\" font-family=\"sans-serif\">\n";
    out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out += definitions();
    out += text(size_ / 2.0, 30, title_, "middle", " font-size=\"20\" font-weight=\"bold\"");
    if (!subtitle_.empty()) out += text(size_ / 2.0, 54, subtitle_, "middle", " font-size=\"15\" fill=\"#333\"");
    out += "<g transform=\"translate(0," + num(header) + ")\">\n";
    out += axes();
    for (std::size_t s = 0; s < series_.size(); ++s) out += draw(series_[s], s);
    out += "</g>\n<g transform=\"translate(0," + num(header + size_) + ")\">\n";
    out += legend();
    out += "</g>\n</svg>\n";
    return out;
  }

  /** Writes svg() to `path`; false if the file cannot be written. */
  bool write(const std::string& path) const {
    std::ofstream file(path, std::ios::binary);
    file << svg();
    return bool(file.flush());
  }

 private:
  std::string title_;
  double extent_;
  int size_;
  std::string subtitle_;
  std::vector<plane_series> series_;

  static constexpr double pi = 3.14159265358979323846;
  static constexpr double font = 16;
  double header_height() const { return subtitle_.empty() ? 44 : 66; }

  // Plane to pixels: y grows downwards in SVG.
  double scale() const { return (size_ / 2.0) / extent_; }
  double px(double re) const { return size_ / 2.0 + re * scale(); }
  double py(double im) const { return size_ / 2.0 - im * scale(); }

  static std::string num(double v) { return svg::num(v); }
  static std::string escape(const std::string& text) { return svg::escape(text); }
  static std::string text(double x, double y, const std::string& content, const char* anchor,
                          const std::string& attributes = "") {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\"" + attributes + ">" +
           escape(content) + "</text>\n";
  }
  static std::string arrow_id(std::size_t series) { return "arrow" + std::to_string(series); }

  // One arrowhead marker per series colour, and one for the axes.
  std::string definitions() const {
    auto marker = [](const std::string& id, const std::string& color) {
      return "<marker id=\"" + id + "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"8\" "
             "markerHeight=\"8\" orient=\"auto\" markerUnits=\"userSpaceOnUse\">"
             "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"" + color + "\"/></marker>\n";
    };
    std::string s = "<defs>\n" + marker("axis", "#444");
    for (std::size_t i = 0; i < series_.size(); ++i) s += marker(arrow_id(i), series_[i].color);
    return s + "</defs>\n";
  }

  std::string axes() const {
    const double lo = 8, hi = size_ - 8, o = size_ / 2.0;
    std::string s = "<g stroke=\"#444\" stroke-width=\"1.2\">\n";
    s += "<line x1=\"" + num(lo) + "\" y1=\"" + num(o) + "\" x2=\"" + num(hi) + "\" y2=\"" + num(o) +
         "\" marker-end=\"url(#axis)\"/>\n";
    s += "<line x1=\"" + num(o) + "\" y1=\"" + num(hi) + "\" x2=\"" + num(o) + "\" y2=\"" + num(lo) +
         "\" marker-end=\"url(#axis)\"/>\n";
    for (int t = -int(extent_); t <= int(extent_); ++t) {
      if (t == 0) continue;
      s += "<line x1=\"" + num(px(t)) + "\" y1=\"" + num(o - 5) + "\" x2=\"" + num(px(t)) + "\" y2=\"" +
           num(o + 5) + "\"/>\n";
      s += "<line x1=\"" + num(o - 5) + "\" y1=\"" + num(py(t)) + "\" x2=\"" + num(o + 5) + "\" y2=\"" +
           num(py(t)) + "\"/>\n";
    }
    s += "</g>\n";
    s += "<circle cx=\"" + num(o) + "\" cy=\"" + num(o) + "\" r=\"" + num(scale()) +
         "\" fill=\"none\" stroke=\"#999\" stroke-width=\"1\" stroke-dasharray=\"5 4\"/>\n";
    const std::string grey = " fill=\"#444\" font-size=\"" + num(font) + "\"";
    s += text(hi - 4, o - 10, "Re", "end", grey);
    s += text(o + 10, lo + 14, "Im", "start", grey);
    s += text(o - 6, o + font + 2, "0", "end", grey);
    const double d = std::sqrt(0.5);
    s += text(px(d) + 8, py(-d) + 14, "|z| = 1", "start", " fill=\"#777\" font-size=\"13\"");
    return s;
  }

  // Dots, labels and step arrows of one series.
  std::string draw(const plane_series& series, std::size_t index) const {
    std::string s = "<g>\n";
    const std::string& c = series.color;
    for (std::size_t k = 0; k + 1 < series.points.size(); ++k) {
      const plane_point& a = series.points[k];
      const plane_point& b = series.points[k + 1];
      const std::string step = k < series.steps.size() ? series.steps[k] : "";
      s += arrow(a, b, series, index, step);
    }
    // Each distinct position once; labels of repeated positions are merged.
    std::vector<plane_point> shown;
    for (const plane_point& p : series.points) {
      bool repeated = false;
      for (plane_point& q : shown)
        if (std::hypot(p.re - q.re, p.im - q.im) < 1e-9) {
          if (q.label.empty()) q.label = p.label;
          else if (q.label != p.label && !p.label.empty()) q.label += " = " + p.label;
          repeated = true;
        }
      if (!repeated) shown.push_back(p);
    }
    for (const plane_point& p : shown) {
      s += "<circle cx=\"" + num(px(p.re)) + "\" cy=\"" + num(py(p.im)) + "\" r=\"" + num(series.dot_radius) +
           "\" fill=\"" + c + "\"/>\n";
      s += label(p, series);
    }
    return s + "</g>\n";
  }

  // The label `label_distance` pixels from the point along the radius (outwards when positive),
  // turned `label_turn` counter-clockwise off it (30° clears the axes); a white halo keeps it
  // legible over lines.
  std::string label(const plane_point& p, const plane_series& series) const {
    const std::string& color = series.color;
    const double distance = series.label_distance, size = series.label_size;
    const double r = std::hypot(p.re, p.im),
                 angle = (r > 0 ? std::atan2(p.im, p.re) : pi / 4) + series.label_turn * pi / 180;
    const double ux = std::cos(angle) * (distance < 0 ? -1 : 1), uy = std::sin(angle) * (distance < 0 ? -1 : 1);
    const double d = std::fabs(distance);
    const double x = px(p.re) + ux * d, y = py(p.im) - uy * d + size * 0.3 - uy * size * 0.4;
    const char* anchor = ux > 0.3 ? "start" : ux < -0.3 ? "end" : "middle";
    return text(x, y, p.label, anchor,
                " fill=\"" + color + "\" font-size=\"" + num(size) +
                    "\" font-weight=\"bold\" stroke=\"white\" stroke-width=\"4\" paint-order=\"stroke\"");
  }

  // An arrow from a to b: an arc about the origin when a and b are equally far from it.
  std::string arrow(const plane_point& a, const plane_point& b, const plane_series& series,
                    std::size_t index, const std::string& step) const {
    const std::string stroke = "fill=\"none\" stroke=\"" + series.color +
                               "\" stroke-width=\"2\" marker-end=\"url(#" + arrow_id(index) + ")\"";
    const double ra = std::hypot(a.re, a.im), rb = std::hypot(b.re, b.im);
    const bool arc = series.style == step_style::arc && ra > 0 && std::fabs(ra - rb) < 1e-9 * ra;
    if (!arc) {
      // A chord, shortened at both ends so that it stops at the dots.
      const double dx = px(b.re) - px(a.re), dy = py(b.im) - py(a.im), length = std::hypot(dx, dy);
      if (length < 3 * series.dot_radius) return "";
      const double t = (series.dot_radius + 3) / length;
      std::string s = "<line x1=\"" + num(px(a.re) + dx * t) + "\" y1=\"" + num(py(a.im) + dy * t) + "\" x2=\"" +
                      num(px(b.re) - dx * t) + "\" y2=\"" + num(py(b.im) - dy * t) + "\" " + stroke + "/>\n";
      if (!step.empty())
        s += text((px(a.re) + px(b.re)) / 2 - dy / length * 14, (py(a.im) + py(b.im)) / 2 + dx / length * 14 + 5,
                  step, "middle", " fill=\"" + series.color + "\" font-size=\"14\"");
      return s;
    }
    // The turn from a to b, counter-clockwise in (0, 2π); a whole turn would be drawn as nothing.
    const double from = std::atan2(a.im, a.re);
    double turn = std::atan2(b.im, b.re) - from;
    while (turn <= 0) turn += 2 * pi;
    const double radius = ra * series.arc_scale, pixels = radius * scale();
    const double gap = (series.dot_radius + 4) / pixels;  // radians left free at each end, clear of the dots
    if (turn <= 2 * gap) return "";
    const double start = from + gap, end = from + turn - gap;
    std::string s = "<path d=\"M" + num(px(radius * std::cos(start))) + "," + num(py(radius * std::sin(start))) +
                    " A" + num(pixels) + "," + num(pixels) + " 0 " + (turn - 2 * gap > pi ? "1" : "0") + " 0 " +
                    num(px(radius * std::cos(end))) + "," + num(py(radius * std::sin(end))) + "\" " + stroke +
                    "/>\n";
    if (!step.empty()) {
      const double middle = from + turn / 2, r = radius - 22 / scale();
      s += text(px(r * std::cos(middle)), py(r * std::sin(middle)) + 5, step, "middle",
                " fill=\"" + series.color + "\" font-size=\"14\"");
    }
    return s;
  }

  std::string legend() const {
    std::string s;
    double y = 20;
    for (std::size_t i = 0; i < series_.size(); ++i, y += 22) {
      s += "<line x1=\"20\" y1=\"" + num(y - 5) + "\" x2=\"48\" y2=\"" + num(y - 5) + "\" stroke=\"" +
           series_[i].color + "\" stroke-width=\"2\" marker-end=\"url(#" + arrow_id(i) + ")\"/>\n";
      s += text(56, y, series_[i].name, "start", " font-size=\"14\"");
    }
    return s;
  }
};

}  // namespace example
