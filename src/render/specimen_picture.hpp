#pragma once
// Specimen pictures: the grains of a 2D specimen with its bonds, contact forces, walls, flaws and
// micro-cracks, drawn with cairo into a PNG (docs/pictures.md shows what each picture means).
//
// Layout: the title on top; the specimen in the left part (centred across, top-aligned), fitted
// into it with a fixed physical-to-pixel mapping (one scale for x and y, y up) computed from the
// bounding box of the disks, walls and flaws, or from PictureOptions::view for frames that must
// share one mapping; a scale bar below the specimen; legends and the colour bar in a panel on the
// right, never over the specimen (the panel is as wide as its longest text needs).
// compute_picture_layout() returns that mapping, so callers (and tests) can place marks on it.
//
// Layers, bottom to top: disks, bonds, force chains (contacts), flaws, cracks, walls.
// Three entry points draw the three pictures a rock-mechanics reader expects:
//   render_specimen_png       grains (plain, by group or by a scalar) + bonds, walls, flaws, cracks
//   render_force_chain_png    contact forces as lines of width ~ |F| over faint grains
//   render_displacement_png   grains coloured by displacement (the paper's Fig. 7b)

#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/picture_types.hpp"

namespace creepdem {

/// What to draw. All spans may be empty; the specimen needs at least one disk, wall or flaw.
struct SpecimenPicture {
    std::string title;                       ///< plain UTF-8 text over the picture; may be empty
    PictureDisks disks;
    std::span<const PictureSegment> walls;     ///< platens and side walls
    std::span<const PictureSegment> bonds;     ///< intact bonds, centre to centre
    std::span<const PictureSegment> contacts;  ///< contacts with their normal force in `value` [N]
    std::span<const PictureSegment> flaws;     ///< pre-existing flaws (pre-cracks)
    std::span<const PictureCrack> cracks;      ///< micro-cracks (broken bonds)
    std::vector<std::string> group_names;    ///< legend text of group i (ByGroup); missing: "group i"
};

enum class DiskColouring {
    Plain,    ///< light grey
    ByGroup,  ///< a pale colour per PictureDisks::group, with a legend
    ByValue,  ///< viridis by PictureDisks::value, with a colour bar
};

struct PictureOptions {
    int width_px = 1100;   ///< [px], in [16, 16384]
    int height_px = 1400;  ///< [px], in [16, 16384]
    DiskColouring colouring = DiskColouring::Plain;
    bool faint_disks = false;  ///< very light grey disks (the background of force-chain pictures)
    bool show_disks = true;
    bool show_bonds = true;
    bool show_contacts = false;  ///< force chains
    bool show_walls = true;
    bool show_flaws = true;
    bool show_cracks = true;
    bool show_scale_bar = true;
    bool show_legend = true;  ///< the right-hand panel (legends, colour bar)
    /// The physical box to fit into the picture; empty: the bounding box of disks, walls and flaws.
    std::optional<PictureBounds> view;

    // DiskColouring::ByValue
    std::string value_label = "value";  ///< colour-bar heading, with its unit ("|u| [mm]")
    double value_display_scale = 1.0;   ///< colour-bar numbers are value x this (1e3: m -> mm)
    /// Colour range, in value units (before value_display_scale); NaN: the data's min / max.
    double value_min = std::numeric_limits<double>::quiet_NaN();
    double value_max = std::numeric_limits<double>::quiet_NaN();

    // Force chains (contacts)
    double force_max = 0.0;  ///< |F| that gets the widest line [N]; <= 0: the largest |F| drawn
    double force_min_width_px = 0.3;
    /// Widest line, as a fraction of the mean disk radius in pixels.
    double force_max_width_radius_fraction = 0.8;

    // Displacement arrows (render_displacement_png only): one arrow per cell of a square grid of
    // arrow_spacing_radii x mean radius, from the disk nearest the cell centre, along (ux, uy), the
    // longest 0.9 cell long (lengths are exaggerated; the legend says by how much).
    bool show_arrows = false;
    double arrow_spacing_radii = 8.0;
    /// Displacement that gets the longest arrow [m] (pictures compared side by side share it); <= 0:
    /// the largest displacement drawn.
    double arrow_displacement_max = 0.0;

    double scale_bar_m = 0.0;  ///< scale-bar length [m]; <= 0: a round length near 1/4 of the view width
};

/// The physical-to-pixel mapping of a picture: pixel = (ox + scale (x - x_min), oy - scale (y - y_min)),
/// in cairo's convention (pixel (i, j) covers [i, i+1) x [j, j+1)).
struct PictureLayout {
    int width_px = 0, height_px = 0;
    PictureBounds view;      ///< the physical box drawn [m]
    double scale = 0.0;      ///< [px / m]
    double origin_x = 0.0;   ///< pixel x of view.x_min
    double origin_y = 0.0;   ///< pixel y of view.y_min (the bottom edge of the specimen area)
    double panel_x = 0.0;    ///< left edge of the legend panel [px] (= width_px when there is none)
    double font_px = 0.0;    ///< base font size [px]
    double mean_radius_px = 0.0;

    [[nodiscard]] double px(double x) const { return origin_x + scale * (x - view.x_min); }
    [[nodiscard]] double py(double y) const { return origin_y - scale * (y - view.y_min); }
};

/// The mapping render_specimen_png() uses for these inputs. Throws like render_specimen_png().
[[nodiscard]] PictureLayout compute_picture_layout(const SpecimenPicture& picture, const PictureOptions& options);

/// Draws `picture` into `png` (atomically: temp file + rename; parent directories are created).
/// Throws std::invalid_argument for spans of different lengths (a programming error) and InputError
/// for unusable inputs (non-finite positions, radii <= 0, nothing to draw, a bad size) and when the
/// file cannot be written (the message names the path; no temporary file is left).
PictureLayout render_specimen_png(const SpecimenPicture& picture, const std::filesystem::path& png,
                                  const PictureOptions& options = {});

/// Options for a force-chain picture: faint disks, contacts on, bonds and cracks off.
[[nodiscard]] PictureOptions force_chain_options();

/// Force chains: every contact of picture.contacts as a line between the centres, width
/// max(force_min_width_px, w_max |F| / F_max) with w_max = force_max_width_radius_fraction x mean disk
/// radius [px]; compression dark navy, tension orange; the strongest drawn last (on top).
PictureLayout render_force_chain_png(const SpecimenPicture& picture, const std::filesystem::path& png,
                                     const PictureOptions& options = force_chain_options());

enum class DisplacementComponent { Magnitude, X, Y };

/// Options for a displacement picture of `component`: ByValue colouring, colour bar in mm
/// ("|u| [mm]", "u_x [mm]", "u_y [mm]", value_display_scale 1e3), no bonds, no cracks.
[[nodiscard]] PictureOptions displacement_options(DisplacementComponent component = DisplacementComponent::Magnitude);

/// Grain displacement picture (Xia et al. 2021, Fig. 7b): disks coloured (viridis) by the chosen
/// component of their displacement (ux, uy) [m] since a reference state; picture.disks.value is
/// ignored (replaced by that component) and options.colouring is forced to ByValue. Arrows are
/// drawn when options.show_arrows is set.
PictureLayout render_displacement_png(const SpecimenPicture& picture, std::span<const double> ux,
                                      std::span<const double> uy, DisplacementComponent component,
                                      const std::filesystem::path& png,
                                      const PictureOptions& options = displacement_options());

}  // namespace creepdem
