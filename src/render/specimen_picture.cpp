#include "render/specimen_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "render/cairo_canvas.hpp"
#include "render/colours.hpp"

namespace creepdem {

namespace {

using detail::Canvas;
using detail::LegendEntry;
using detail::TextAlign;

bool finite(double v) { return std::isfinite(v); }

void check_inputs(const SpecimenPicture& pic) {
    const PictureDisks& d = pic.disks;
    const std::size_t n = d.x.size();
    if (d.y.size() != n || d.radius.size() != n) {
        throw std::invalid_argument(fmt::format("specimen picture: disks x, y, radius have {}, {}, {} entries", n,
                                                d.y.size(), d.radius.size()));
    }
    if (!d.group.empty() && d.group.size() != n) {
        throw std::invalid_argument(fmt::format("specimen picture: {} disks but {} group entries", n, d.group.size()));
    }
    if (!d.value.empty() && d.value.size() != n) {
        throw std::invalid_argument(fmt::format("specimen picture: {} disks but {} values", n, d.value.size()));
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(d.x[i]) || !finite(d.y[i])) {
            throw InputError(fmt::format("specimen picture: disk {} has a non-finite position ({}, {})", i, d.x[i], d.y[i]));
        }
        if (!(d.radius[i] > 0.0) || !finite(d.radius[i])) {
            throw InputError(fmt::format("specimen picture: disk {} has radius {}; expected > 0", i, d.radius[i]));
        }
    }
    const auto check_segments = [](std::span<const PictureSegment> segs, const char* what) {
        for (std::size_t i = 0; i < segs.size(); ++i) {
            const PictureSegment& s = segs[i];
            if (!finite(s.x0) || !finite(s.y0) || !finite(s.x1) || !finite(s.y1) || !finite(s.value)) {
                throw InputError(fmt::format("specimen picture: {} {} has a non-finite coordinate or value", what, i));
            }
        }
    };
    check_segments(pic.walls, "wall");
    check_segments(pic.bonds, "bond");
    check_segments(pic.contacts, "contact");
    check_segments(pic.flaws, "flaw");
    for (std::size_t i = 0; i < pic.cracks.size(); ++i) {
        const PictureCrack& c = pic.cracks[i];
        if (!finite(c.x) || !finite(c.y) || !finite(c.angle_deg) || !finite(c.length)) {
            throw InputError(fmt::format("specimen picture: crack {} has a non-finite field", i));
        }
    }
}

struct BoundsBuilder {
    PictureBounds b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    void add(double x, double y, double r = 0.0) {
        b.x_min = std::min(b.x_min, x - r);
        b.x_max = std::max(b.x_max, x + r);
        b.y_min = std::min(b.y_min, y - r);
        b.y_max = std::max(b.y_max, y + r);
    }
    [[nodiscard]] bool empty() const { return !(b.x_max >= b.x_min); }
};

PictureBounds data_bounds(const SpecimenPicture& pic, const PictureOptions& opt) {
    BoundsBuilder bb;
    for (std::size_t i = 0; i < pic.disks.x.size(); ++i) bb.add(pic.disks.x[i], pic.disks.y[i], pic.disks.radius[i]);
    const auto add_segments = [&](std::span<const PictureSegment> segs) {
        for (const PictureSegment& s : segs) {
            bb.add(s.x0, s.y0);
            bb.add(s.x1, s.y1);
        }
    };
    if (opt.show_walls) add_segments(pic.walls);
    if (opt.show_flaws) add_segments(pic.flaws);
    if (bb.empty()) {
        throw InputError("specimen picture: nothing to fit into the picture (no disks, walls or flaws) and no view box given");
    }
    return bb.b;
}

double mean_radius(const PictureDisks& d) {
    if (d.radius.empty()) return 0.0;
    return std::accumulate(d.radius.begin(), d.radius.end(), 0.0) / static_cast<double>(d.radius.size());
}

bool has_panel(const SpecimenPicture& pic, const PictureOptions& opt) {
    if (!opt.show_legend) return false;
    return !pic.disks.x.empty() || (opt.show_cracks && !pic.cracks.empty()) || (opt.show_flaws && !pic.flaws.empty()) ||
           (opt.show_contacts && !pic.contacts.empty()) || (opt.show_walls && !pic.walls.empty());
}

struct ValueRange {
    double lo = 0.0, hi = 1.0;
};

ValueRange value_range(const PictureDisks& d, const PictureOptions& opt) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (const double v : d.value) {
        if (finite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (!(hi >= lo)) lo = hi = 0.0;
    if (finite(opt.value_min)) lo = opt.value_min;
    if (finite(opt.value_max)) hi = opt.value_max;
    if (!(hi > lo)) hi = lo + (lo != 0.0 ? std::abs(lo) * 1e-6 : 1.0);
    return {lo, hi};
}

void draw_disks(const Canvas& canvas, const SpecimenPicture& pic, const PictureOptions& opt, const PictureLayout& lay) {
    cairo_t* cr = canvas.cr();
    const PictureDisks& d = pic.disks;
    const bool by_group = opt.colouring == DiskColouring::ByGroup && !d.group.empty();
    const bool by_value = opt.colouring == DiskColouring::ByValue && !d.value.empty();
    const ValueRange range = value_range(d, opt);
    const Rgb plain = rgb_from_hex(opt.faint_disks ? colours::kFaintDiskFill : colours::kDiskFill);
    const Rgb outline = rgb_from_hex(opt.faint_disks ? colours::kFaintDiskOutline : colours::kDiskOutline);
    const double outline_w = std::clamp(0.08 * lay.mean_radius_px, 0.3, 1.0);
    cairo_set_line_width(cr, outline_w);
    for (std::size_t i = 0; i < d.x.size(); ++i) {
        Rgb fill = plain;
        if (by_group) fill = group_colour(d.group[i]);
        if (by_value && finite(d.value[i])) fill = viridis((d.value[i] - range.lo) / (range.hi - range.lo));
        cairo_new_path(cr);
        cairo_arc(cr, lay.px(d.x[i]), lay.py(d.y[i]), d.radius[i] * lay.scale, 0.0, 2.0 * M_PI);
        canvas.set_colour(fill);
        cairo_fill_preserve(cr);
        if (by_value) {
            canvas.set_colour({0.0, 0.0, 0.0}, 0.25);  // a dark rim keeps grains apart on any colour
        } else {
            canvas.set_colour(outline);
        }
        cairo_stroke(cr);
    }
}

void draw_segments(const Canvas& canvas, std::span<const PictureSegment> segs, const PictureLayout& lay, double width,
                   const Rgb& colour, cairo_line_cap_t cap) {
    cairo_t* cr = canvas.cr();
    cairo_set_line_cap(cr, cap);
    cairo_set_line_width(cr, width);
    canvas.set_colour(colour);
    for (const PictureSegment& s : segs) {
        cairo_move_to(cr, lay.px(s.x0), lay.py(s.y0));
        cairo_line_to(cr, lay.px(s.x1), lay.py(s.y1));
    }
    cairo_stroke(cr);  // one path: overlapping ends do not darken each other
}

double force_scale(const SpecimenPicture& pic, const PictureOptions& opt) {
    if (opt.force_max > 0.0) return opt.force_max;
    double fmax = 0.0;
    for (const PictureSegment& s : pic.contacts) fmax = std::max(fmax, std::abs(s.value));
    return fmax;
}

double force_max_width_px(const PictureOptions& opt, const PictureLayout& lay) {
    return std::max(opt.force_min_width_px, opt.force_max_width_radius_fraction * lay.mean_radius_px);
}

void draw_force_chains(const Canvas& canvas, const SpecimenPicture& pic, const PictureOptions& opt,
                       const PictureLayout& lay) {
    cairo_t* cr = canvas.cr();
    const double fmax = force_scale(pic, opt);
    const double w_max = force_max_width_px(opt, lay);
    std::vector<std::size_t> order(pic.contacts.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(pic.contacts[a].value) < std::abs(pic.contacts[b].value);
    });
    const Rgb compression = rgb_from_hex(colours::kCompression);
    const Rgb tension = rgb_from_hex(colours::kTension);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const std::size_t i : order) {
        const PictureSegment& s = pic.contacts[i];
        const double f = std::abs(s.value);
        const double w = fmax > 0.0 ? std::min(w_max, std::max(opt.force_min_width_px, w_max * f / fmax))
                                    : opt.force_min_width_px;
        canvas.line(lay.px(s.x0), lay.py(s.y0), lay.px(s.x1), lay.py(s.y1), w, s.value < 0.0 ? tension : compression);
    }
}

double crack_width_px(const PictureLayout& lay) { return std::max(2.0, 0.5 * lay.mean_radius_px); }

void draw_cracks(const Canvas& canvas, const SpecimenPicture& pic, const PictureLayout& lay) {
    cairo_t* cr = canvas.cr();
    const double default_length = 2.0 * lay.mean_radius_px / std::max(lay.scale, 1e-300);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const PictureCrackType type : {PictureCrackType::Tension, PictureCrackType::Shear}) {
        cairo_set_line_width(cr, crack_width_px(lay));
        canvas.set_colour(rgb_from_hex(type == PictureCrackType::Tension ? colours::kTensionCrack : colours::kShearCrack));
        for (const PictureCrack& c : pic.cracks) {
            if (c.type != type) continue;
            const double length = c.length > 0.0 ? c.length : default_length;
            const double half_px = std::max(1.5, 0.5 * length * lay.scale);
            const double a = c.angle_deg * M_PI / 180.0;
            const double dx = half_px * std::cos(a), dy = half_px * std::sin(a);
            const double cx = lay.px(c.x), cy = lay.py(c.y);
            cairo_move_to(cr, cx - dx, cy + dy);  // pixel y points down
            cairo_line_to(cr, cx + dx, cy - dy);
            cairo_stroke(cr);
        }
    }
}

void draw_scale_bar(const Canvas& canvas, const PictureOptions& opt, const PictureLayout& lay) {
    const double view_w = lay.view.x_max - lay.view.x_min;
    const double length = opt.scale_bar_m > 0.0 ? opt.scale_bar_m : detail::nice_floor(0.25 * view_w);
    const double len_px = length * lay.scale;
    const double f = lay.font_px;
    const double x0 = lay.origin_x;
    const double y = lay.origin_y + 1.5 * f;
    cairo_t* cr = canvas.cr();
    cairo_rectangle(cr, x0, y - 0.18 * f, len_px, 0.36 * f);
    canvas.set_colour({0.0, 0.0, 0.0});
    cairo_fill(cr);
    canvas.line(x0, y - 0.45 * f, x0, y + 0.45 * f, 1.5, {0.0, 0.0, 0.0});
    canvas.line(x0 + len_px, y - 0.45 * f, x0 + len_px, y + 0.45 * f, 1.5, {0.0, 0.0, 0.0});
    canvas.text(x0 + len_px + 0.6 * f, y, detail::format_length(length), f);
}

std::string count_text(const char* what, std::size_t n) { return fmt::format("{} (n = {})", what, n); }

/// One boxed legend of the right-hand panel, with an optional line of small text under it.
struct LegendBlock {
    std::string heading;
    std::vector<LegendEntry> entries;
    std::string note;
};

/// The legends of the panel, top to bottom. `force_swatch_px` is the width of the force-chain swatches.
std::vector<LegendBlock> legend_blocks(const SpecimenPicture& pic, const PictureOptions& opt, double force_swatch_px) {
    std::vector<LegendBlock> blocks;
    const PictureDisks& d = pic.disks;
    const bool by_group = opt.colouring == DiskColouring::ByGroup && !d.group.empty();
    const bool by_value = opt.colouring == DiskColouring::ByValue && !d.value.empty();

    LegendBlock layers;
    if (opt.show_disks && !d.x.empty() && !by_group && !by_value) {
        const Rgb fill = rgb_from_hex(opt.faint_disks ? colours::kFaintDiskFill : colours::kDiskFill);
        layers.entries.push_back({LegendEntry::Swatch::Disk, fill, 0.0, count_text("grains", d.x.size()),
                                  rgb_from_hex(colours::kDiskOutline)});
    }
    if (opt.show_bonds && !pic.bonds.empty()) {
        layers.entries.push_back(
            {LegendEntry::Swatch::Line, rgb_from_hex(colours::kBond), 1.5, count_text("bonds", pic.bonds.size())});
    }
    if (opt.show_walls && !pic.walls.empty()) {
        layers.entries.push_back({LegendEntry::Swatch::Line, rgb_from_hex(colours::kWall), 5.0, "platens / walls"});
    }
    if (opt.show_flaws && !pic.flaws.empty()) {
        layers.entries.push_back(
            {LegendEntry::Swatch::Line, rgb_from_hex(colours::kFlaw), 5.0, count_text("flaws", pic.flaws.size())});
    }
    if (!layers.entries.empty()) blocks.push_back(std::move(layers));

    if (opt.show_cracks && !pic.cracks.empty()) {
        std::size_t tension = 0;
        for (const PictureCrack& c : pic.cracks) tension += c.type == PictureCrackType::Tension ? 1 : 0;
        blocks.push_back({fmt::format("Micro-cracks: {}", pic.cracks.size()),
                          {{LegendEntry::Swatch::Line, rgb_from_hex(colours::kTensionCrack), 4.0, count_text("tension", tension)},
                           {LegendEntry::Swatch::Line, rgb_from_hex(colours::kShearCrack), 4.0,
                            count_text("shear", pic.cracks.size() - tension)}},
                          ""});
    }

    if (opt.show_contacts && !pic.contacts.empty()) {
        std::size_t tension = 0;
        for (const PictureSegment& c : pic.contacts) tension += c.value < 0.0 ? 1 : 0;
        blocks.push_back({"Contact forces",
                          {{LegendEntry::Swatch::Line, rgb_from_hex(colours::kCompression), force_swatch_px,
                            count_text("compression", pic.contacts.size() - tension)},
                           {LegendEntry::Swatch::Line, rgb_from_hex(colours::kTension), force_swatch_px,
                            count_text("tension", tension)}},
                          fmt::format("line width ∝ |F|; widest: {} N", detail::format_tick(force_scale(pic, opt)))});
    }

    if (by_group) {
        std::map<std::uint32_t, std::size_t> counts;
        for (const std::uint32_t g : d.group) ++counts[g];
        LegendBlock groups{"Grains", {}, ""};
        constexpr std::size_t kMaxRows = 12;
        for (const auto& [g, n] : counts) {
            if (groups.entries.size() == kMaxRows) {
                groups.note = fmt::format("... and {} more groups", counts.size() - kMaxRows);
                break;
            }
            const std::string name = g < pic.group_names.size() ? pic.group_names[g] : fmt::format("group {}", g);
            groups.entries.push_back({LegendEntry::Swatch::Disk, group_colour(g), 0.0, fmt::format("{} (n = {})", name, n),
                                      rgb_from_hex(colours::kDiskOutline)});
        }
        blocks.push_back(std::move(groups));
    }
    return blocks;
}

/// Width the panel's contents need [px].
double panel_content_width(const SpecimenPicture& pic, const PictureOptions& opt, double f) {
    double w = 0.0;
    for (const LegendBlock& b : legend_blocks(pic, opt, 0.0)) {
        w = std::max(w, detail::legend_width(b.heading, b.entries, f));
        if (!b.note.empty()) w = std::max(w, detail::measure_text_width(b.note, 0.8 * f));
    }
    if (opt.colouring == DiskColouring::ByValue && !pic.disks.value.empty()) {
        const ValueRange range = value_range(pic.disks, opt);
        w = std::max(w, detail::colour_bar_width(range.lo * opt.value_display_scale, range.hi * opt.value_display_scale,
                                                 opt.value_label, f));
    }
    return w;
}

void draw_panel(const Canvas& canvas, const SpecimenPicture& pic, const PictureOptions& opt, const PictureLayout& lay,
                std::span<const std::string> extra_lines) {
    const double f = lay.font_px;
    const double x = lay.panel_x;
    const double w = static_cast<double>(lay.width_px) - lay.panel_x - std::max(10.0, 0.6 * f);
    double y = lay.py(lay.view.y_max);
    const double gap = 0.8 * f;
    const double force_swatch = std::min(force_max_width_px(opt, lay), 0.8 * f);
    for (const LegendBlock& b : legend_blocks(pic, opt, force_swatch)) {
        y = detail::draw_legend(canvas, x, y, w, b.heading, b.entries, f);
        if (!b.note.empty()) {
            canvas.text(x, y + 0.8 * f, b.note, 0.8 * f);
            y += 1.6 * f;
        }
        y += gap;
    }
    if (opt.colouring == DiskColouring::ByValue && !pic.disks.value.empty()) {
        const ValueRange range = value_range(pic.disks, opt);
        const double specimen_h = lay.origin_y - lay.py(lay.view.y_max);
        const double bar_h = std::max(4.0 * f, std::min(0.45 * specimen_h, lay.origin_y - y - 3.0 * f));
        y = detail::draw_colour_bar(canvas, x, y, bar_h, range.lo * opt.value_display_scale,
                                    range.hi * opt.value_display_scale, opt.value_label, f) + gap;
    }
    for (const std::string& line : extra_lines) {
        canvas.text(x, y + 0.5 * f, line, 0.8 * f);
        y += 1.3 * f;
    }
}

struct Arrow {
    double x, y, ux, uy;
};

/// One arrow per grid cell, from the disk nearest the cell centre (deterministic: ties keep the lower index).
std::vector<Arrow> pick_arrows(const PictureDisks& d, std::span<const double> ux, std::span<const double> uy,
                               double cell) {
    struct Pick {
        std::size_t index = 0;
        double dist2 = std::numeric_limits<double>::infinity();
    };
    std::map<std::pair<long, long>, Pick> cells;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
        if (!finite(ux[i]) || !finite(uy[i])) continue;
        const double fx = d.x[i] / cell, fy = d.y[i] / cell;
        const auto key = std::make_pair(static_cast<long>(std::floor(fx)), static_cast<long>(std::floor(fy)));
        const double ddx = fx - std::floor(fx) - 0.5, ddy = fy - std::floor(fy) - 0.5;
        Pick& p = cells[key];
        if (ddx * ddx + ddy * ddy < p.dist2) p = {i, ddx * ddx + ddy * ddy};
    }
    std::vector<Arrow> arrows;
    arrows.reserve(cells.size());
    for (const auto& [key, p] : cells) arrows.push_back({d.x[p.index], d.y[p.index], ux[p.index], uy[p.index]});
    return arrows;
}

/// Draws the arrows and returns the exaggeration factor (arrow length / displacement).
double draw_arrows(const Canvas& canvas, const std::vector<Arrow>& arrows, double cell, const PictureLayout& lay,
                   double given_max) {
    double umax = given_max;
    if (!(umax > 0.0))
        for (const Arrow& a : arrows) umax = std::max(umax, std::hypot(a.ux, a.uy));
    if (!(umax > 0.0)) return 0.0;
    const double k = 0.9 * cell / umax;  // physical arrow length per metre of displacement
    cairo_t* cr = canvas.cr();
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    const double lw = std::clamp(0.25 * lay.mean_radius_px, 1.0, 3.0);
    for (const Arrow& a : arrows) {
        const double len_px = std::hypot(a.ux, a.uy) * k * lay.scale;
        if (len_px < 1.0) continue;
        const double x0 = lay.px(a.x), y0 = lay.py(a.y);
        const double x1 = lay.px(a.x + k * a.ux), y1 = lay.py(a.y + k * a.uy);
        const double dir = std::atan2(y1 - y0, x1 - x0);
        const double head = std::min(0.35 * len_px, 4.0 * lw);
        canvas.line(x0, y0, x1, y1, lw, {0.0, 0.0, 0.0}, 0.85);
        cairo_move_to(cr, x1, y1);
        cairo_line_to(cr, x1 - head * std::cos(dir - 0.45), y1 - head * std::sin(dir - 0.45));
        cairo_line_to(cr, x1 - head * std::cos(dir + 0.45), y1 - head * std::sin(dir + 0.45));
        cairo_close_path(cr);
        canvas.set_colour({0.0, 0.0, 0.0}, 0.85);
        cairo_fill(cr);
    }
    return k;
}

PictureLayout render_impl(const SpecimenPicture& pic, const std::filesystem::path& png, const PictureOptions& opt,
                          std::span<const double> arrow_ux, std::span<const double> arrow_uy) {
    const PictureLayout lay = compute_picture_layout(pic, opt);
    const Canvas canvas(lay.width_px, lay.height_px);
    cairo_t* cr = canvas.cr();

    // Clip the specimen layers to the view (a view box smaller than the specimen must not spill
    // into the legend panel), with a margin so that walls on the edge keep their full width.
    cairo_save(cr);
    const double pad = 0.5 * lay.font_px;
    cairo_rectangle(cr, lay.px(lay.view.x_min) - pad, lay.py(lay.view.y_max) - pad,
                    (lay.view.x_max - lay.view.x_min) * lay.scale + 2.0 * pad,
                    (lay.view.y_max - lay.view.y_min) * lay.scale + 2.0 * pad);
    cairo_clip(cr);
    if (opt.show_disks) draw_disks(canvas, pic, opt, lay);
    if (opt.show_bonds && !pic.bonds.empty()) {
        draw_segments(canvas, pic.bonds, lay, std::clamp(0.12 * lay.mean_radius_px, 0.5, 1.5), rgb_from_hex(colours::kBond),
                      CAIRO_LINE_CAP_BUTT);
    }
    if (opt.show_contacts) draw_force_chains(canvas, pic, opt, lay);
    if (opt.show_flaws && !pic.flaws.empty()) {
        draw_segments(canvas, pic.flaws, lay, std::max(3.0, 0.7 * lay.mean_radius_px), rgb_from_hex(colours::kFlaw),
                      CAIRO_LINE_CAP_ROUND);
    }
    if (opt.show_cracks) draw_cracks(canvas, pic, lay);
    double arrow_factor = 0.0;
    if (!arrow_ux.empty()) {
        const double mean_r = mean_radius(pic.disks);
        const double cell = std::max(opt.arrow_spacing_radii, 1.0) * mean_r;
        if (cell > 0.0) arrow_factor = draw_arrows(canvas, pick_arrows(pic.disks, arrow_ux, arrow_uy, cell), cell, lay,
                                                 opt.arrow_displacement_max);
    }
    if (opt.show_walls && !pic.walls.empty()) {
        draw_segments(canvas, pic.walls, lay, std::clamp(0.7 * lay.mean_radius_px, 3.0, 8.0), rgb_from_hex(colours::kWall),
                      CAIRO_LINE_CAP_SQUARE);
    }
    cairo_restore(cr);

    if (!pic.title.empty()) {
        canvas.text(static_cast<double>(lay.width_px) / 2.0, 1.2 * lay.font_px, pic.title, 1.15 * lay.font_px,
                    TextAlign::Centre, true);
    }
    if (opt.show_scale_bar) draw_scale_bar(canvas, opt, lay);
    if (lay.panel_x < static_cast<double>(lay.width_px)) {
        std::vector<std::string> extra;
        if (arrow_factor > 0.0) {
            extra.emplace_back("arrows: displacement,");
            extra.push_back(fmt::format("exaggerated × {}", detail::format_tick(arrow_factor)));
        }
        draw_panel(canvas, pic, opt, lay, extra);
    }
    canvas.write_png(png);
    return lay;
}

}  // namespace

PictureLayout compute_picture_layout(const SpecimenPicture& pic, const PictureOptions& opt) {
    check_inputs(pic);
    PictureLayout lay;
    lay.width_px = opt.width_px;
    lay.height_px = opt.height_px;
    if (opt.width_px < 16 || opt.height_px < 16 || opt.width_px > 16384 || opt.height_px > 16384) {
        throw InputError(fmt::format("picture size {}x{} px: each side must be in [16, 16384] px", opt.width_px,
                                     opt.height_px));
    }
    lay.view = opt.view ? *opt.view : data_bounds(pic, opt);
    const PictureBounds& v = lay.view;
    if (!finite(v.x_min) || !finite(v.x_max) || !finite(v.y_min) || !finite(v.y_max) || !(v.x_max > v.x_min) ||
        !(v.y_max > v.y_min)) {
        throw InputError(fmt::format("specimen picture: view box x [{}, {}], y [{}, {}] m is empty", v.x_min, v.x_max,
                                     v.y_min, v.y_max));
    }
    const double w = opt.width_px, h = opt.height_px;
    lay.font_px = std::clamp(std::min(w, h) / 55.0, 10.0, 30.0);
    const double f = lay.font_px;
    const double margin = std::max(10.0, 0.02 * std::min(w, h));
    const double top = pic.title.empty() ? margin : 2.4 * f + 0.5 * margin;
    const double bottom = opt.show_scale_bar ? 3.0 * f : margin;
    // The panel is as wide as its widest legend text (at least 12 font sizes, at most 45 % of the picture).
    const double panel_w =
        has_panel(pic, opt) ? std::clamp(panel_content_width(pic, opt, f) + std::max(10.0, 0.6 * f), 12.0 * f, 0.45 * w)
                            : 0.0;
    lay.panel_x = w - panel_w;
    const double area_w = std::max(1.0, w - panel_w - 2.0 * margin);
    const double area_h = std::max(1.0, h - top - bottom);
    const double bw = v.x_max - v.x_min, bh = v.y_max - v.y_min;
    lay.scale = std::min(area_w / bw, area_h / bh);
    lay.origin_x = margin + 0.5 * (area_w - lay.scale * bw);
    lay.origin_y = top + lay.scale * bh;  // top-aligned: spare height goes to the bottom, under the scale bar
    lay.mean_radius_px = mean_radius(pic.disks) * lay.scale;
    if (panel_w > 0.0) lay.panel_x = std::max(lay.panel_x, lay.origin_x + lay.scale * bw + margin);
    return lay;
}

PictureLayout render_specimen_png(const SpecimenPicture& picture, const std::filesystem::path& png,
                                  const PictureOptions& options) {
    return render_impl(picture, png, options, {}, {});
}

PictureOptions force_chain_options() {
    PictureOptions o;
    o.faint_disks = true;
    o.show_contacts = true;
    o.show_bonds = false;
    o.show_cracks = false;
    return o;
}

PictureLayout render_force_chain_png(const SpecimenPicture& picture, const std::filesystem::path& png,
                                     const PictureOptions& options) {
    PictureOptions o = options;
    o.show_contacts = true;
    return render_impl(picture, png, o, {}, {});
}

PictureOptions displacement_options(DisplacementComponent component) {
    PictureOptions o;
    o.colouring = DiskColouring::ByValue;
    o.show_bonds = false;
    o.show_cracks = false;
    o.value_display_scale = 1e3;
    switch (component) {
        case DisplacementComponent::Magnitude: o.value_label = "displacement |u| [mm]"; break;
        case DisplacementComponent::X: o.value_label = "displacement u_x [mm]"; break;
        case DisplacementComponent::Y: o.value_label = "displacement u_y [mm]"; break;
    }
    return o;
}

PictureLayout render_displacement_png(const SpecimenPicture& picture, std::span<const double> ux,
                                      std::span<const double> uy, DisplacementComponent component,
                                      const std::filesystem::path& png, const PictureOptions& options) {
    const std::size_t n = picture.disks.x.size();
    if (ux.size() != n || uy.size() != n) {
        throw std::invalid_argument(
            fmt::format("displacement picture: {} disks but {} ux and {} uy values", n, ux.size(), uy.size()));
    }
    std::vector<double> value(n);
    for (std::size_t i = 0; i < n; ++i) {
        switch (component) {
            case DisplacementComponent::Magnitude: value[i] = std::hypot(ux[i], uy[i]); break;
            case DisplacementComponent::X: value[i] = ux[i]; break;
            case DisplacementComponent::Y: value[i] = uy[i]; break;
        }
    }
    SpecimenPicture pic = picture;
    pic.disks.value = value;
    PictureOptions o = options;
    o.colouring = DiskColouring::ByValue;
    if (o.show_arrows) return render_impl(pic, png, o, ux, uy);
    return render_impl(pic, png, o, {}, {});
}

}  // namespace creepdem
