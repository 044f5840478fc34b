// What the GP-map verbs (map-test, changes, survey-plan) share: the component option, walk spans,
// telling a project input from a walk, the database of readings a map is built from, and the
// fitted model as JSON.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli_args.h"
#include "gpmap/gp_model.h"
#include "gpmap/gp_observations.h"
#include "io/json_writer.h"
#include "survey/walk.h"

namespace lodestone::cli {

// --component F|H|Z: the rotation-invariant components a map is meant for (Z tilt-compensated);
// any other component key is accepted too.
Component map_component(const std::string& key);
// "Z" for the tilt-compensated vertical (the name the map verbs use), else component_name().
std::string map_component_name(Component c);

// --NAME A:B as fractions of a walk's duration, 0 <= A < B <= 1 (default 0:1).
std::pair<double, double> span_option(const Args& args, const std::string& name);
// Indices of the samples between fractions a and b of a walk's duration (b = 1 keeps the last).
std::vector<std::size_t> span_indices(const Walk& w, std::pair<double, double> span);
// The part of a walk between fractions a and b of its duration.
Walk walk_span(const Walk& w, std::pair<double, double> span);

// A .lodestone project, or a fingerprint CSV (its header names a "site" or "n" column, which a
// walk CSV does not have); anything else is read as walks.
bool is_project(const std::string& path);

// The database of a map from the verb's positionals: the fingerprints of the --site of each
// project, the readings of each walk (within db_span, all of them), one group per input. Throws
// GpError when no map can be made from it.
GpInput database_input(const Args& args, Component c, std::pair<double, double> db_span);

// {"kernel", "mean_ut", "signal_sd_ut", "length_scale_m", "noise_sd_ut", "calibration_sd_ut",
//  "reading_sd_ut"} as the value of the key the caller has written.
void write_hyper_json(JsonWriter& w, const GpHyper& h);

}  // namespace lodestone::cli
