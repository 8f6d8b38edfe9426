#pragma once
/// \file number_range.h
/// The range a number a user gives must lie in: an option of a verb, a spin box of a page. Each
/// request's ranges are stated once, beside the options they bound (fit_ranges in
/// core/calib/estimator.h, train_ranges in core/nn/train.h), so that the command line, the GUI
/// and the use case's validate() accept the same values.

#include <string>

namespace accelcal {

/// A real range; an open end excludes its bound. Units are those of the option it bounds.
struct NumberRange
{
    double lo = 0.0, hi = 0.0;
    bool loOpen = false, hiOpen = false;

    /// Finite and inside.
    bool contains(double v) const;
    /// "from 0 to 10", "from 0 to below 1", "above 0 and at most 1000", "above 0 and below 1".
    std::string describe() const;
};

/// A range of whole numbers, both ends included.
struct WholeRange
{
    long long lo = 0, hi = 0;

    bool contains(long long v) const { return v >= lo && v <= hi; }
    /// "from 1 to 10000000".
    std::string describe() const;
};

} // namespace accelcal
