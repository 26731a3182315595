#include "analysis/creep_displacement.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include "analysis/compose_runs.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/text_file.hpp"
#include "render/side_by_side.hpp"
#include "render/specimen_picture.hpp"

namespace creepdem::analysis {

namespace fs = std::filesystem;

namespace {

// The largest and the root-mean-square |u| of a field [m].
struct FieldSize {
    double max = 0.0, rms = 0.0;
};
FieldSize field_size(const DisplacementField& f) {
    FieldSize s;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        const double u = std::hypot(f.ux[i], f.uy[i]);
        s.max = std::max(s.max, u);
        s.rms += u * u;
    }
    if (!f.x.empty()) s.rms = std::sqrt(s.rms / static_cast<double>(f.x.size()));
    return s;
}

// The colour scale of pictures compared side by side: the 99.5th percentile of |u| over every grain
// of every field, so that a few rattlers (loose grains that move alone) do not turn the rest dark;
// larger values saturate.
double common_scale(const std::vector<const DisplacementField*>& fields) {
    std::vector<double> u;
    for (const DisplacementField* f : fields)
        for (std::size_t i = 0; i < f->x.size(); ++i) u.push_back(std::hypot(f->ux[i], f->uy[i]));
    if (u.empty()) return 0.0;
    const auto q = u.begin() + static_cast<std::ptrdiff_t>(0.995 * static_cast<double>(u.size() - 1));
    std::nth_element(u.begin(), q, u.end());
    return *q;
}

// Grains coloured by |u| in micrometres, arrows on a given scale; `u_max` (> 0) fixes both so that
// pictures put side by side compare.
void render_field(const DisplacementField& f, const std::string& title, const std::string& label, double u_max,
                  const fs::path& png, int width_px = PictureOptions{}.width_px) {
    SpecimenPicture pic;
    pic.title = title;
    pic.disks = {f.x, f.y, f.radius, {}, {}};
    PictureOptions o = displacement_options(DisplacementComponent::Magnitude);
    o.value_label = label;
    o.value_display_scale = 1e6;  // m -> µm: creep displacements are micrometres
    o.show_arrows = true;
    o.height_px = static_cast<int>(std::lround(static_cast<double>(width_px) * o.height_px / o.width_px));
    o.width_px = width_px;
    if (u_max > 0.0) {
        o.value_min = 0.0;
        o.value_max = u_max;
        o.arrow_displacement_max = u_max;
    }
    render_displacement_png(pic, f.ux, f.uy, DisplacementComponent::Magnitude, png, o);
}

}  // namespace

AffineFit fit_affine(const DisplacementField& f) {
    const std::size_t n = f.x.size();
    if (n < 3) throw InputError(fmt::format("affine fit: {} grains; at least 3 are needed", n));
    double mx = 0.0, my = 0.0, mux = 0.0, muy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += f.x[i];
        my += f.y[i];
        mux += f.ux[i];
        muy += f.uy[i];
    }
    const double dn = static_cast<double>(n);
    mx /= dn, my /= dn, mux /= dn, muy /= dn;
    // Normal equations of u = u_mean + G (x - x_mean), per component.
    double sxx = 0.0, sxy = 0.0, syy = 0.0, sxux = 0.0, syux = 0.0, sxuy = 0.0, syuy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = f.x[i] - mx, dy = f.y[i] - my;
        sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
        sxux += dx * f.ux[i], syux += dy * f.ux[i];
        sxuy += dx * f.uy[i], syuy += dy * f.uy[i];
    }
    const double det = sxx * syy - sxy * sxy;
    if (!(det > 1e-12 * std::max(sxx * syy, 1e-300)))
        throw InputError(fmt::format("affine fit: the {} grains lie on one line", n));
    AffineFit a;
    a.gxx = (syy * sxux - sxy * syux) / det;
    a.gxy = (sxx * syux - sxy * sxux) / det;
    a.gyx = (syy * sxuy - sxy * syuy) / det;
    a.gyy = (sxx * syuy - sxy * sxuy) / det;
    a.bx = mux - a.gxx * mx - a.gxy * my;
    a.by = muy - a.gyx * mx - a.gyy * my;
    a.nonaffine = f;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = f.x[i] - mx, dy = f.y[i] - my;
        a.nonaffine.ux[i] = f.ux[i] - (mux + a.gxx * dx + a.gxy * dy);
        a.nonaffine.uy[i] = f.uy[i] - (muy + a.gyx * dx + a.gyy * dy);
    }
    return a;
}

std::string displacement_csv(const DisplacementField& f) {
    std::string out = "x,y,radius,ux,uy\n";
    auto it = std::back_inserter(out);
    for (std::size_t i = 0; i < f.x.size(); ++i)
        fmt::format_to(it, "{},{},{},{},{}\n", f.x[i], f.y[i], f.radius[i], f.ux[i], f.uy[i]);
    return out;
}

DisplacementField read_displacement_csv(const fs::path& path) {
    const std::vector<std::string> columns = {"x", "y", "radius", "ux", "uy"};
    const CsvTable t = read_csv(path, columns);
    auto take = [&](const char* name) {
        const auto c = t.column(name);
        return std::vector<double>(c.begin(), c.end());
    };
    DisplacementField f{take("x"), take("y"), take("radius"), take("ux"), take("uy")};
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        if (!std::isfinite(f.x[i]) || !std::isfinite(f.y[i]) || !std::isfinite(f.ux[i]) || !std::isfinite(f.uy[i]) ||
            !(f.radius[i] > 0.0 && std::isfinite(f.radius[i])))
            throw InputError(fmt::format("{}:{}: expected finite x, y, ux, uy and a radius > 0", path.string(),
                                         t.line_numbers[i]));
    }
    return f;
}

fs::path creep_displacement_csv(const fs::path& run_dir, int stage) {
    return run_dir / "creep_displacement" / fmt::format("stage{}.csv", stage);
}

void write_creep_displacement(const DisplacementField& field, const fs::path& run_dir, int stage, const std::string& title) {
    write_file_atomically(creep_displacement_csv(run_dir, stage), displacement_csv(field));
    render_field(field, title, "|u| in the hold [µm]", 0.0,
                 run_dir / "pictures" / fmt::format("stage{}_creep_displacement.png", stage));
}

std::vector<fs::path> compose_creep_displacements(const std::vector<fs::path>& run_dirs, const fs::path& out,
                                                  const CreepComposeOptions& options) {
    if (run_dirs.empty()) throw InputError("compose: no run directories given");
    if (!options.labels.empty() && options.labels.size() != run_dirs.size()) {
        throw InputError(fmt::format("compose: --labels has {} entries but {} run directories were given",
                                     options.labels.size(), run_dirs.size()));
    }
    if (options.panel_width_px < 200 || options.panel_width_px > 4000)
        throw InputError(fmt::format("compose: --panel-width {} px: expected 200 to 4000", options.panel_width_px));
    int stage = options.stage;
    if (stage <= 0) {  // the last stage every run held to its end
        for (int k = 1;; ++k) {
            const bool all = std::all_of(run_dirs.begin(), run_dirs.end(),
                                         [&](const fs::path& d) { return fs::exists(creep_displacement_csv(d, k)); });
            if (!all) break;
            stage = k;
        }
        if (stage <= 0)
            throw InputError(fmt::format("compose: {} has no creep_displacement/stage1.csv (a creep run in physical "
                                         "time, with pictures, whose first hold ran to its end)",
                                         run_dirs.front().string()));
    }
    std::vector<std::string> labels;
    std::vector<DisplacementField> fields;
    std::vector<AffineFit> fits;
    for (std::size_t k = 0; k < run_dirs.size(); ++k) {
        const fs::path csv = creep_displacement_csv(run_dirs[k], stage);
        if (!fs::exists(csv))
            throw InputError(fmt::format("{}: no creep displacement of stage {} (its hold did not run to its end, or "
                                         "the run is explicit or has no pictures)", csv.string(), stage));
        labels.push_back(options.labels.empty() ? run_label(read_run_summary(run_dirs[k]), run_dirs[k]) : options.labels[k]);
        fields.push_back(read_displacement_csv(csv));
        fits.push_back(fit_affine(fields.back()));
    }
    prepare_output_directory(out);
    std::vector<const DisplacementField*> totals, residuals;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        totals.push_back(&fields[k]);
        residuals.push_back(&fits[k].nonaffine);
    }
    const double u_max = common_scale(totals), r_max = common_scale(residuals);
    const fs::path panels = out / ".panels";
    std::vector<fs::path> total_png, residual_png;
    std::vector<std::string> titles;
    std::string table = "run,label,stage,strain_xx,strain_yy,shear_xy,max_u_m,rms_u_m,max_nonaffine_m,rms_nonaffine_m\n";
    auto it = std::back_inserter(table);
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const FieldSize u = field_size(fields[k]), r = field_size(fits[k].nonaffine);
        titles.push_back(labels[k]);
        total_png.push_back(panels / fmt::format("total_{}.png", k));
        residual_png.push_back(panels / fmt::format("nonaffine_{}.png", k));
        render_field(fields[k], fmt::format("stage {}: rms |u| {:.3g} µm", stage, 1e6 * u.rms),
                     "|u| in the hold [µm]",
                     u_max > 0.0 ? u_max : 1e-300, total_png.back(), options.panel_width_px);
        render_field(fits[k].nonaffine,
                     fmt::format("stage {} non-affine: rms {:.3g} µm", stage, 1e6 * r.rms),
                     "|u - uniform strain| [µm]", r_max > 0.0 ? r_max : 1e-300, residual_png.back(),
                     options.panel_width_px);
        fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{}\n", k + 1, csv_text(labels[k]), stage, fits[k].gxx, fits[k].gyy,
                       0.5 * (fits[k].gxy + fits[k].gyx), u.max, u.rms, r.max, r.rms);
    }
    std::vector<fs::path> written = {out / "creep_displacement.png", out / "creep_displacement_nonaffine.png",
                                     out / "creep_displacement.csv"};
    render_side_by_side_png(total_png, titles, written[0]);
    render_side_by_side_png(residual_png, titles, written[1]);
    write_file_atomically(written[2], table);
    fs::remove_all(panels);
    return written;
}

}  // namespace creepdem::analysis
