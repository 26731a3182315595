#pragma once
// Line plots rendered to PNG by gnuplot. render_png() writes three files side by side:
//   name.dat  the data, one gnuplot data block per series ("index i"), 17 significant digits;
//   name.gp   the gnuplot script, which re-renders the picture when run from that directory
//             (`cd dir && gnuplot name.gp`) and is meant to be edited by hand;
//   name.png  the picture (pngcairo, 1200x800), produced atomically: gnuplot writes a temporary
//             sibling that is renamed into place only after gnuplot exited 0 and the file is a PNG.
// Titles and labels are plain text (gnuplot's enhanced-text markup is off, so "_" and "^" print as
// themselves); UTF-8 such as "ε" or "Pa·s" is fine.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace creepdem {

enum class SeriesStyle { Lines, Points, LinesPoints };

struct Series {
    std::string label;                   ///< legend entry (plain text)
    std::vector<double> x;               ///< abscissae, in the plot's x unit
    std::vector<double> y;               ///< ordinates, same length as x
    bool on_y2 = false;                  ///< plot against the right-hand axis (y2_label)
    SeriesStyle style = SeriesStyle::Lines;
    double line_width = 2.0;             ///< [gnuplot line-width units]
    int dash_type = 1;                   ///< gnuplot dashtype: 1 solid, 2 dashed, 3 dotted, ...
    std::string color;                   ///< e.g. "#1f77b4" or "dark-red"; empty: gnuplot's cycle
};

/// A vertical line across the plot at x, labelled near the top (e.g. the unloading time).
struct VerticalMarker {
    double x = 0.0;     ///< position, in the plot's x unit
    std::string label;  ///< text next to the line; may be empty
    double label_height = 0.96;  ///< where the label sits, as a fraction of the plot height (graph units)
};

struct LinePlot {
    std::string title;
    std::string x_label;   ///< with unit, e.g. "time t [s]"
    std::string y_label;   ///< with unit
    std::string y2_label;  ///< right axis; shown only if a series has on_y2
    std::vector<Series> series;
    std::vector<VerticalMarker> markers;
    std::string key_position = "right bottom";  ///< gnuplot "set key" position words
    double y_max = std::numeric_limits<double>::quiet_NaN();   ///< top of the y axis; NaN = automatic
    double y2_max = std::numeric_limits<double>::quiet_NaN();  ///< top of the y2 axis; NaN = automatic
    bool log_y = false;    ///< logarithmic y axis (every y must then be > 0)
};

/// Writes `png` with its `.gp` and `.dat` siblings (same stem). Throws InputError for an unusable
/// plot (no series, x/y of different lengths) or when gnuplot is not installed, and SimulationError
/// when gnuplot fails; no partial PNG is left behind either way.
void render_png(const LinePlot& plot, const std::filesystem::path& png);

/// Text as a single-quoted gnuplot string literal: quotes doubled, control characters (newlines)
/// replaced by spaces, so no title can end the string or the command.
std::string gnuplot_quote(const std::string& text);

}  // namespace creepdem
