#pragma once
/// \file plan.h
/// Trial plans: which placements to slide or hold, in what order. Placements are fixture-to-
/// rail rotations (session.h); tilted ones come from a 45° wedge under the fixture.

#include "core/base/diagnosis.h"
#include "core/model/session.h"

#include <string>
#include <vector>

namespace accelcal {

struct PlannedTrial
{
    std::string id;
    TrialKind kind = TrialKind::Slide;
    Placement placement;
    double distanceMm = 150.0; ///< slide length between the stops
    double durationS = 2.0;    ///< how long the push should take
    /// What the technician does (plan.*: docs/formats.md, "Diagnoses"): english() for the
    /// command line, worded in the user's language by the GUI; faces and axes are names.
    Diagnosis instruction;
};

/// The plan AccelCal recommends: 24 face-up slides (every face up, four rail directions each),
/// 24 slides on the 45° wedge (every cube edge up, two rail directions each) and 36 static holds
/// on the wedge (leaning forward, backward and sideways: every edge with both signs, each a fresh
/// mount, because placement error averages down only with the number of mounts). It determines the
/// linear model, the cross-product terms A and every combination of S that rail data can see; the
/// "1 g sphere" combinations stay undetermined (docs/physics.md §2) unless fast slides are added
/// ("dynamic").
std::vector<PlannedTrial> recommendedPlan();
/// The six faces held still (classic six-position): A and the sphere are undetermined.
std::vector<PlannedTrial> facesPlan();
/// One placement (+z up, +x along), slid six times: one direction of gravity, one rail direction.
std::vector<PlannedTrial> oneRailPlan();
/// The recommended plan with fast, long slides (≈0.3 g): the sphere combinations become
/// observable, so the full quadratic model is determined.
std::vector<PlannedTrial> dynamicPlan();

/// Plan by name: "recommended", "faces", "one-rail", "dynamic". Returns false if unknown.
bool planByName(const std::string &name, std::vector<PlannedTrial> &out);
/// The names planByName accepts.
std::vector<std::string> planNames();

/// A wedge placement: the face placement (up, along) tilted by `angleDeg` about the rail's
/// x axis (the carriage leans sideways) or, with `aboutRailY`, about the rail's y axis.
Placement wedgePlacement(const std::string &up, const std::string &along, double angleDeg,
                         bool aboutRailY);

/// Every candidate placement the planner knows (faces × rail directions, wedge poses), used to
/// rank what to add next.
std::vector<PlannedTrial> candidatePlacements();

} // namespace accelcal
