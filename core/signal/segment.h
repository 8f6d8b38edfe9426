#pragma once
/// \file segment.h
/// Rest / motion segmentation of one trial window (docs/physics.md §2), from the data alone. A
/// smooth hand slide changes its acceleration slowly: its variance over a short window hardly rises
/// above a cheap sensor's noise, but its mean leaves the rest mean by several σ for a second. So
/// motion is found from both:
///   deviation  z_k = Σ_axes (m_k,a − μ_a)² / (σ_a²·(1/n_w + 1/N_r))   (χ²₃ at rest)
///   variance   v_k = Σ_axes var_k,a  >  thresholdFactor · Σ_axes σ_a²
/// with m_k the moving mean over meanWindowS, var_k the moving variance over varianceWindowS, μ and
/// σ the rest mean and per-sample noise (re-estimated from the rests found), N_r the rest count.
/// Motion is detected where z > detectChi2 or the variance test fires (when neither does, z over
/// longMeanWindowS is tried: the slowest slides), extended while
/// z > extendChi2 (hysteresis), and the integration window is padded by padS + padFraction ×
/// its length into the rests, keeping at least minRestS of rest at each end: integrating rest
/// costs only noise (which the trial covariance carries), cutting motion biases the displacement.

#include "core/base/diagnosis.h"
#include "core/io/samples.h"
#include "core/model/session.h"

#include <string>

namespace accelcal {

struct SegmentOptions
{
    double meanWindowS = 0.3;     ///< moving-mean window of the deviation statistic, s
    double longMeanWindowS = 1.0; ///< its second window, used when the first finds no motion, s
    double varianceWindowS = 0.2; ///< moving-variance window, s
    double thresholdFactor = 4.0; ///< variance test: motion above this × the rest level
    double detectChi2 = 30.0;     ///< deviation statistic that detects motion (χ²₃: p ≈ 1e-6)
    double extendChi2 = 9.0;      ///< deviation statistic that extends it (χ²₃: p ≈ 0.03)
    double minRestS = 0.3;        ///< shortest rest kept at each end of a slide, s
    double minBurstS = 0.1;       ///< motion shorter than this is a bump, not a slide, s
    double mergeGapS = 0.8;       ///< quiet spells shorter than this (a cruise at constant
                                  ///< speed) are part of the same slide
    double padS = 0.15;           ///< integration margin on each side: padS + padFraction × the
    double padFraction = 0.25;    ///< detected motion's length (clipped to keep minRestS)
    double edgeS = 0.25;          ///< motion closer than this to a window edge touches it, s
};

/// Sample index ranges [begin, end) into the SampleSeries.
struct Span
{
    std::size_t begin = 0, end = 0;
    std::size_t size() const { return end - begin; }
};

struct Segmentation
{
    bool ok = false;
    Diagnosis reason;                   ///< why the trial was rejected (segment.*; empty when ok)
    Span window;                        ///< the whole trial window
    Span restBefore, motion, restAfter; ///< slides: motion is the integration window (padded)
    Span detected;                      ///< slides: the motion as detected, before padding
    Vec3 restMean = Vec3::Zero();       ///< raw rest mean
    Vec3 restSigma = Vec3::Zero();      ///< per-axis rest noise, raw units (1σ per sample)
    double restLevel = 0.0;             ///< rest total variance (raw units²)
    double threshold = 0.0;             ///< variance threshold used (raw units²)
    double peakChi2 = 0.0;              ///< largest deviation statistic in the window
};

/// Segments trial `trial` of the recording. Slides need rest → one motion burst → rest;
/// static trials must be still throughout. Never throws; a rejection sets ok = false and a
/// reason naming the offending times.
Segmentation segmentTrial(const SampleSeries &samples, const Trial &trial,
                          const SegmentOptions &opt = {});

} // namespace accelcal
