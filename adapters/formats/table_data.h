#pragma once
/// \file table_data.h
/// A session's table experiments and verification run (docs/formats.md), paired with their
/// reference CSVs (`t,fx,fy,fz`, resolved against the manifest's folder).

#include "adapters/formats/session_json.h"
#include "core/verify/noise_floor.h"
#include "core/verify/table_pairs.h"

namespace accelcal {

/// All samples inside the `table` section's experiment windows with their reference.
/// Throws InputError if the session has no `table` section or the reference is unusable.
PairedSeries loadTablePairs(const LoadedSession &session, const std::string &manifestName);
/// All samples inside the `verification` window with their reference. Throws InputError if the
/// session has no `verification` section or the reference is unusable.
PairedSeries loadVerificationPairs(const LoadedSession &session, const std::string &manifestName);

/// The raw per-sample noise of the session for the verification's noise floor, measured on its
/// rests (noiseFromRests, core/verify/noise_floor.h): the windows of its static trials if it has
/// two or more, else the table experiments whose reference is still (the tilt holds: every
/// axis of the reference within 1e-3 m/s² over the window). Throws InputError if it has
/// neither.
RawNoise measureSessionNoise(const LoadedSession &session, const std::string &manifestName);

/// 1 / the median time step of `samples` (Hz); 0 with fewer than two samples.
double sampleRateHz(const SampleSeries &samples);

} // namespace accelcal
