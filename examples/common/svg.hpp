// examples/common/svg.hpp: the pieces of an SVG document the examples' drawings share: numbers,
// text, lines, polygons and arrowheads, and a document that collects them and writes a file.
// Example code, not part of hamilton: it uses <string>, <vector> and <fstream>.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace example::svg {

/** v with at most two decimals and no trailing zeros: "12.5", "-3", "0". */
inline std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

/** text with the five XML specials escaped. */
inline std::string escape(const std::string& text) {
  std::string s;
  for (char c : text) {
    if (c == '&') s += "&amp;";
    else if (c == '<') s += "&lt;";
    else if (c == '>') s += "&gt;";
    else if (c == '"') s += "&quot;";
    else s += c;
  }
  return s;
}

/** A point of the drawing, in pixels (y grows downwards). */
struct pixel {
  double x, y;
};

/** <text> at (x, y) with the anchor "start", "middle" or "end" and further attributes. */
inline std::string text(double x, double y, const std::string& content, const char* anchor,
                        const std::string& attributes = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\" " + attributes + ">" +
         escape(content) + "</text>\n";
}
/** <line> from a to b. */
inline std::string line(pixel a, pixel b, const std::string& attributes) {
  return "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" + num(b.y) + "\" " +
         attributes + "/>\n";
}
/** <polyline> through the points (open) or <polygon> (closed). */
inline std::string path(const std::vector<pixel>& points, bool closed, const std::string& attributes) {
  std::string s = closed ? "<polygon points=\"" : "<polyline points=\"";
  for (std::size_t k = 0; k < points.size(); ++k)
    s.append(k ? " " : "").append(num(points[k].x)).append(",").append(num(points[k].y));
  return s + "\" " + attributes + "/>\n";
}
/** <rect>. */
inline std::string rect(double x, double y, double width, double height, const std::string& attributes) {
  return "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" " + attributes + "/>\n";
}
/** The attributes of text with a white halo, legible over lines. */
inline std::string halo(const std::string& attributes) {
  return attributes + " stroke=\"white\" stroke-width=\"4\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
}

/** Places short labels beside points so that they do not overlap each other or the points:
 *  each label takes the first of twelve directions around its point (starting from the one
 *  asked for) where its box is free. Sizes are estimates from the font size. */
class label_placer {
 public:
  /** Marks a point (a dot) that labels must keep clear of. */
  void avoid(pixel p, double radius = 6) { taken_.push_back({p.x - radius, p.y - radius, p.x + radius, p.y + radius}); }

  /** The baseline position (with text-anchor "middle") of `text` near p, `distance` pixels away,
   *  preferably in the direction (dx, dy). */
  pixel place(pixel p, const std::string& text, double font_size, double distance, double dx, double dy) {
    std::size_t glyphs = 0;
    for (char c : text) glyphs += (static_cast<unsigned char>(c) & 0xc0) != 0x80;  // UTF-8 lead bytes
    const double w = 0.62 * font_size * double(glyphs) + 2, h = font_size;
    const double start = std::atan2(dy, dx);
    for (int ring = 0; ring < 3; ++ring)
      for (int k = 0; k < 12; ++k) {
        const double a = start + (k % 2 ? 1 : -1) * ((k + 1) / 2) * 3.14159265358979323846 / 6;
        const double r = distance + ring * font_size * 0.8;
        // The box's centre sits r away; its size is added along the direction so that it clears p.
        const double cx = p.x + std::cos(a) * (r + w / 2 * std::fabs(std::cos(a))),
                     cy = p.y + std::sin(a) * (r + h / 2 * std::fabs(std::sin(a)));
        const area b{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
        bool free = true;
        for (const area& t : taken_) free = free && (b.x1 <= t.x0 || t.x1 <= b.x0 || b.y1 <= t.y0 || t.y1 <= b.y0);
        if (free || (ring == 2 && k == 11)) {
          taken_.push_back(b);
          return {cx, cy + 0.35 * font_size};
        }
      }
    return p;
  }

 private:
  struct area {
    double x0, y0, x1, y1;
  };
  std::vector<area> taken_;
};

/** An SVG document of a fixed size on a white background: elements are appended in drawing order
 *  (later ones on top); arrowhead markers are made on demand, one per colour. */
class document {
 public:
  document(double width, double height) : width_(width), height_(height) {}

  void add(const std::string& element) { body_ += element; }

  /** `marker-end="url(#...)"` for an arrowhead of the colour, sized for lines of about 2 px. */
  std::string arrowhead(const std::string& color) {
    std::size_t k = 0;
    while (k < marker_colors_.size() && marker_colors_[k] != color) ++k;
    if (k == marker_colors_.size()) marker_colors_.push_back(color);
    return "marker-end=\"url(#arrowhead" + std::to_string(k) + ")\"";
  }

  std::string str() const {
    const std::string w = num(width_), h = num(height_);
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
         " " + h + "\" font-family=\"sans-serif\">\n";
    s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<defs>\n";
    for (std::size_t k = 0; k < marker_colors_.size(); ++k)
      s += "<marker id=\"arrowhead" + std::to_string(k) +
           "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"9\" markerHeight=\"9\" orient=\"auto\" "
           "markerUnits=\"userSpaceOnUse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" + marker_colors_[k] +
           "\"/></marker>\n";
    return s + "</defs>\n" + body_ + "</svg>\n";
  }

  /** Writes str() to `file_path`; false if the file cannot be written. */
  bool write(const std::string& file_path) const {
    std::ofstream file(file_path, std::ios::binary);
    file << str();
    return bool(file.flush());
  }

 private:
  double width_, height_;
  std::string body_;
  std::vector<std::string> marker_colors_;
};

}  // namespace example::svg
