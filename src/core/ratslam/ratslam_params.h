// Every constant of geomagnetic RatSLAM as a named parameter: the paper's Table XII on top of the
// OpenRatSLAM code defaults (OpenRatSLAM's config defaults), saved as JSON with every run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "motion/odometry_params.h"

namespace lodestone {

class JsonWriter;
class JsonValue;

// Pose cell network (x, y, theta continuous attractor network).
struct PoseCellParams {
  int dim_xy = 37;               // paper Table XII (OpenRatSLAM code default 21)
  int dim_th = 36;               // OpenRatSLAM pc_dim_th: 10 deg per theta cell
  // Metres per xy cell. OpenRatSLAM's default is 1.0 (pc_cell_x_size); 0.5 is chosen for hand-held
  // indoor walks: 37 cells span 18.5 m before wrapping (the Kok-Solin walks are 4.5-15.3 m across),
  // the experience threshold of 2 cells is 1 m, and walking at 1.4 m/s and 10 Hz moves 0.28 cell
  // per step (<= 1 cell, see the reference's one-cell-per-step rule). The leave-one-walk-out runs
  // on the Kok-Solin walks found 0.25-1.0 m equally good with sequence views; 0.25 m wraps the
  // 15 m library walk onto itself with single-reading views.
  double cell_size_m = 0.5;
  int exc_dim = 7;               // OpenRatSLAM pc_w_e_dim
  double exc_sd = 1.0;           // OpenRatSLAM pc_w_e_var (a standard deviation despite the name)
  int inh_dim = 5;               // OpenRatSLAM pc_w_i_dim
  double inh_sd = 2.0;           // OpenRatSLAM pc_w_i_var
  double global_inhib = 2e-5;    // OpenRatSLAM pc_global_inhib
  int cells_to_avg = 3;          // half-width of the best-pose window (OpenRatSLAM's hard-coded PC_CELLS_TO_AVG)
  double vt_inject_energy = 0.03;  // paper Table XII (OpenRatSLAM default 0.15)
  double vt_active_decay = 1.0;  // OpenRatSLAM vt_active_decay
  double vt_restore = 0.05;      // OpenRatSLAM pc_vt_restore, per view-template message
  // Injected energy E = inject * (ceiling - exp(gain * decay)) / ceiling: OpenRatSLAM's unnamed
  // constants 30 and 1.2, which let an unbroken run of one template inject at most twice.
  double vt_decay_ceiling = 30.0;
  double vt_decay_gain = 1.2;
  // A template injects only once this many templates have been created after it (OpenRatSLAM
  // hard-codes 10), so the templates of the place just left cannot pull the packet back.
  int vt_inject_min_age = 10;
};

// What a magnetic view template holds.
enum class ViewComponents {
  SensorXyz,  // X', Y', Z' in the sensor frame: the paper's equation (7), heading-dependent
  TiltHz,     // tilt-compensated horizontal H and vertical Z: heading-invariant, needs gravity
  TiltFhz,    // F, H and Z (F is redundant with H and Z but weighs the magnitude twice)
  F,          // |B| only: heading- and tilt-invariant, least distinctive
};
std::string_view view_components_key(ViewComponents c);  // "xyz", "hz", "fhz", "f"
std::optional<ViewComponents> view_components_from_key(std::string_view key);
int view_components_size(ViewComponents c);

// Magnetic local view (paper Sec. III-B and Table XII).
struct LocalViewParams {
  ViewComponents components = ViewComponents::SensorXyz;  // paper eq. (7)
  double sigma_ut = 0.67;        // paper Sec. III-B (0.67 uT, "more selective" than localization's 2 uT)
  double match_threshold = 0.5;  // paper Table XII: a new template when the best weight is below it
  // Paper Table XII "recency threshold 40", counted in samples (seed/README.md): a template is a
  // candidate only when it was created more than this many samples ago (8 s at 5 Hz, 4 s at 10 Hz).
  int recency_samples = 40;
  // Beyond the paper: a template of several readings resampled by odometric distance travelled.
  // 1 = a single reading (the paper). With L > 1 the weight is the geometric mean of the L
  // per-reading weights, so match_threshold keeps its per-reading meaning.
  int sequence_length = 1;
  double sequence_spacing_m = 0.25;
};

// Experience map (OpenRatSLAM code defaults).
struct ExperienceMapParams {
  // A new experience when the pose-cell estimate is further than this from the current
  // experience, in cells; x, y and theta cells are mixed as in OpenRatSLAM (exp_delta_pc_threshold).
  double delta_pc_threshold = 2.0;
  double correction = 0.5;       // OpenRatSLAM exp_correction
  int loops = 10;                // OpenRatSLAM exp_loops: relaxation passes after every change
  double initial_heading_deg = 90.0;  // OpenRatSLAM exp_initial_em_deg
};

struct RatSlamParams {
  PoseCellParams pose_cells;
  LocalViewParams local_view;
  ExperienceMapParams experience_map;
  OdometryParams odometry;
};

// Throws std::invalid_argument naming the first bad value (dimensions < 1, an even kernel size,
// non-positive sigma or cell size, a threshold outside (0, 1], ...).
void validate(const RatSlamParams& params);

// {"pose_cells":{...},"local_view":{...},"experience_map":{...},"odometry":{...}}
void write_params(JsonWriter& w, const RatSlamParams& params);
// The four sections as key/object pairs inside an object the caller has opened (for files that
// add a "provenance" section, which params_from_json skips).
void write_param_sections(JsonWriter& w, const RatSlamParams& params);
std::string params_to_json(const RatSlamParams& params, int indent = 2);
// Starts from the defaults and overrides what the document holds, so a file may list only what
// it changes. Throws IoError BadFormat for a syntax error, an unknown section or key (a typo must
// not be ignored silently) or a value of the wrong type; the result is validated. A "provenance"
// section (written by run exports: input, odometry source) is informational and skipped.
RatSlamParams params_from_json(std::string_view text, std::string_view source);
// The same, starting from `base` instead of the defaults (parameter grids, --params plus overrides).
RatSlamParams params_from_json(const JsonValue& doc, std::string_view source, const RatSlamParams& base = {});

}  // namespace lodestone
