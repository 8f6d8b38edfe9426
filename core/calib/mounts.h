#pragma once
/// \file mounts.h
/// Which trials of a session share a mount (docs/physics.md §2, "Mounts"). A mount is one
/// placement of the sensor in the fixture: every trial made on it without remounting sees the
/// same placement error δ, so their rows are correlated through it and the estimator gives the
/// mount one δ, not each trial its own.
///
/// Stated mounts (`trials[].mount`, docs/formats.md) are used as given; a trial without one is a
/// mount of its own. A session that states no mount at all (every version-1 file written before
/// mounts existed) has them inferred from its recording: two trials consecutive in time, in the
/// same nominal placement, share a mount when the recording between their windows shows no
/// handling: no recorder gap and no sample whose raw output leaves the first trial's last rest by
/// more than `handlingG` across the rail's direction (a remount tilts the sensor by far more
/// than that; a slide's acceleration, along the rail, does not count), and the two rests that
/// meet there agree across gravity to within their noise (restChangeSigma, but at least
/// restChangeFloorDeg of tilt): a remount in the same pose moves them by its placement error.

#include "core/base/diagnosis.h"
#include "core/io/samples.h"
#include "core/model/session.h"
#include "core/signal/segment.h"

#include <string>
#include <vector>

namespace accelcal {

struct MountOptions
{
    /// Handling motion: a deviation from the rest across the rail's direction of more than this
    /// (in g of the rest's own magnitude) in at least `handlingSamples` samples.
    double handlingG = 0.05;
    int handlingSamples = 3;
    double restChangeSigma = 5.0;     ///< rests farther apart across gravity: a remount
    double restChangeFloorDeg = 0.02; ///< ... and farther than this tilt (carriage wobble)
};

struct MountAssignment
{
    std::vector<int> mountOf; ///< per trial given: its mount, 0 … count − 1
    int count = 0;            ///< mounts
    bool stated = false;      ///< the session states mounts (none were inferred)
    int inferredShared = 0;   ///< trials that were found to share a mount with the one before
    /// "26 mounts for 52 trials, inferred from the recording (...)" (note.mounts_*): empty when
    /// every trial is a mount of its own and none was inferred.
    Diagnosis note;
};

/// Mounts of `trials` (a session's used trials, each with its segmentation `seg[i]` of
/// `samples`). `seg[i].ok` must hold.
MountAssignment assignMounts(const std::vector<const Trial *> &trials,
                             const std::vector<const Segmentation *> &seg,
                             const SampleSeries &samples, const MountOptions &opt = {});

} // namespace accelcal
