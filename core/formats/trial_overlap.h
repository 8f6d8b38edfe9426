#pragma once
/// \file trial_overlap.h
/// Data counted twice (issue 13): trials whose windows share samples. Every path that fits a
/// session's trials (fit, fit --joint, plan --session, report, the wizard) calls
/// checkTrialOverlaps() once after loading, so all of them warn and refuse alike. Qt-free.

#include "core/io/samples.h"
#include "core/model/session.h"

#include <string>
#include <vector>

namespace accelcal {

/// Two trials whose windows share at least one sample.
struct TrialOverlap
{
    std::size_t first = 0;  ///< index into SessionInfo::trials, first < second
    std::size_t second = 0; ///< index into SessionInfo::trials
    double seconds = 0.0;   ///< length of the time span both windows cover
    bool duplicate = false; ///< both windows hold exactly the same samples
};

/// Every pair of trials whose windows [t_begin, t_end) share samples, ordered by (first, second).
/// Windows that only touch (one ends where the next begins) share none.
std::vector<TrialOverlap> findTrialOverlaps(const SessionInfo &s, const SampleSeries &samples);

/// The one check of all trial-reading paths. An exact duplicate (the same samples window under
/// two trial ids) throws InputError naming the manifest and both trials, unless `allowOverlap`.
/// Returns one warning per overlapping pair (duplicates included once allowed), each naming both
/// trials and the overlap in seconds: "trials 'a' and 'b' overlap by 1.250 s ...".
std::vector<std::string> checkTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                            const std::string &fileName, bool allowOverlap);

} // namespace accelcal
