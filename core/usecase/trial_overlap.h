#pragma once
/// \file trial_overlap.h
/// Data counted twice: trials whose windows share samples. Every path that fits a
/// session's trials (fit, fit --joint, plan --session, report, the wizard) calls
/// checkTrialOverlaps() once after loading, so all of them warn and refuse alike. Qt-free.

#include "core/io/samples.h"
#include "core/model/session.h"

#include <optional>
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

/// The pairs of trials whose windows [t_begin, t_end) share samples. Windows that only touch (one
/// ends where the next begins) share none. O(n log n) in the trials, whatever the overlaps.
struct TrialOverlaps
{
    std::vector<TrialOverlap> pairs; ///< at most maxPairs of them, ordered by (first, second)
    std::size_t total = 0;           ///< how many pairs overlap in all
    /// The exact duplicate with the lowest (first, second), if any (it need not be in pairs).
    std::optional<TrialOverlap> firstDuplicate;
};
constexpr std::size_t kMaxDescribedOverlaps = 50;
TrialOverlaps findTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                std::size_t maxPairs = kMaxDescribedOverlaps);

/// The one check of all trial-reading paths. An exact duplicate (the same samples window under
/// two trial ids) throws InputError naming the manifest and both trials, unless `allowOverlap`.
/// Returns one warning per overlapping pair (duplicates included once allowed), each naming both
/// trials and the overlap in seconds: "trials 'a' and 'b' overlap by 1.250 s ...", for the first
/// kMaxDescribedOverlaps pairs, then one line counting the rest.
std::vector<std::string> checkTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                            const std::string &fileName, bool allowOverlap);

} // namespace accelcal
