// The few SVG pieces the examples draw their plots with: a panel (a data box mapped to a
// rectangle), its frame with ticks and labels, and a polyline in it.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace svg_plot {

// A polyline in an SVG panel whose data box is [x0, x1] × [y0, y1].
struct Panel {
  double left, top, width, height, x0, x1, y0, y1;
  double x(double value) const { return left + (value - x0) / (x1 - x0) * width; }
  double y(double value) const { return top + height - (value - y0) / (y1 - y0) * height; }
};

inline void polyline(std::ostream& svg, const Panel& panel, const std::vector<double>& xs,
                     const std::vector<double>& ys, const std::string& colour, bool dashed) {
  svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\""
      << (dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
  for (size_t k = 0; k < xs.size(); ++k) svg << panel.x(xs[k]) << "," << panel.y(ys[k]) << " ";
  svg << "\"/>\n";
}

inline void frame(std::ostream& svg, const Panel& panel, const std::string& title, const std::string& y_label) {
  svg << "<rect x=\"" << panel.left << "\" y=\"" << panel.top << "\" width=\"" << panel.width << "\" height=\""
      << panel.height << "\" fill=\"none\" stroke=\"#444\"/>\n";
  svg << "<text x=\"" << panel.left << "\" y=\"" << panel.top - 8 << "\" font-size=\"14\">" << title << "</text>\n";
  for (int tick = 0; tick <= 4; ++tick) {
    const double t = panel.x0 + tick * (panel.x1 - panel.x0) / 4, v = panel.y0 + tick * (panel.y1 - panel.y0) / 4;
    svg << "<text x=\"" << panel.x(t) - 8 << "\" y=\"" << panel.top + panel.height + 16 << "\" font-size=\"11\">" << t
        << "</text>\n";
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", v);
    svg << "<text x=\"" << panel.left - 58 << "\" y=\"" << panel.y(v) + 4 << "\" font-size=\"11\">" << label
        << "</text>\n";
  }
  svg << "<text x=\"" << panel.left + panel.width / 2 << "\" y=\"" << panel.top + panel.height + 32
      << "\" font-size=\"12\">t (s)</text>\n";
  svg << "<text x=\"" << panel.left - 58 << "\" y=\"" << panel.top - 8 + panel.height / 2 - 12
      << "\" font-size=\"12\">" << y_label << "</text>\n";
}

}  // namespace svg_plot
