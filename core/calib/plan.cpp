#include "core/calib/plan.h"

#include "core/model/constants.h"

#include <Eigen/Geometry>

#include <cmath>

namespace accelcal {

namespace {
const char *const kAxes[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};

bool perpendicular(const std::string &a, const std::string &b)
{
    return a[1] != b[1];
}

Placement facePlacement(const std::string &up, const std::string &along)
{
    Placement p;
    std::string why;
    placementFromUpAlong(up, along, p.R, why);
    p.up = up;
    p.along = along;
    return p;
}

PlannedTrial slide(const std::string &id, const Placement &p, double mm, double s,
                   const Diagnosis &how)
{
    PlannedTrial t;
    t.id = id;
    t.kind = TrialKind::Slide;
    t.placement = p;
    t.distanceMm = mm;
    t.durationS = s;
    t.instruction = how;
    return t;
}

std::string id(const char *prefix, std::size_t n)
{
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%02zu", prefix, n);
    return buf;
}

/// The instruction `code` for the fixture face `face` (up, or on the wedge) and the axis `along`
/// the rail.
Diagnosis planInstruction(DiagnosisCode code, const std::string &face,
                          const std::string &along = {})
{
    Diagnosis d{code, {DiagnosisArg::name(face)}, {}};
    if (!along.empty())
        d.args.push_back(DiagnosisArg::name(along));
    return d;
}

} // namespace

Placement wedgePlacement(const std::string &up, const std::string &along, double angleDeg,
                         bool aboutRailY)
{
    Placement p = facePlacement(up, along);
    const Vec3 axis = aboutRailY ? Vec3::UnitY() : Vec3::UnitX();
    p.R = Eigen::AngleAxisd(angleDeg * kPi / 180.0, axis).toRotationMatrix() * p.R;
    p.up.clear();
    p.along.clear();
    return p;
}

std::vector<PlannedTrial> facesPlan()
{
    // The classic six-position calibration: each face up once, held still.
    std::vector<PlannedTrial> plan;
    const std::pair<const char *, const char *> faces[6] = {
        {"+z", "+x"}, {"-z", "+x"}, {"+x", "+y"}, {"-x", "+y"}, {"+y", "+z"}, {"-y", "+z"}};
    for (const auto &[up, along] : faces) {
        PlannedTrial t;
        t.id = id("f", plan.size() + 1);
        t.kind = TrialKind::Static;
        t.placement = facePlacement(up, along);
        t.durationS = 3.0;
        t.instruction = planInstruction(DiagnosisCode::PlanFaceHold, up);
        plan.push_back(t);
    }
    return plan;
}

std::vector<PlannedTrial> oneRailPlan()
{
    // One placement, slid six times: gravity is seen along a single fixture direction and only
    // fixture x is ever moved along the rail.
    std::vector<PlannedTrial> plan;
    for (int k = 0; k < 6; ++k)
        plan.push_back(slide(id("r", plan.size() + 1), facePlacement("+z", "+x"), 150.0, 2.0,
                             planInstruction(DiagnosisCode::PlanFaceSlide, "+z", "+x")));
    return plan;
}

std::vector<PlannedTrial> candidatePlacements()
{
    std::vector<PlannedTrial> c;
    for (const char *up : kAxes)
        for (const char *along : kAxes)
            if (perpendicular(up, along))
                c.push_back(slide(std::string("face ") + up + " up, " + along + " along",
                                  facePlacement(up, along), 150.0, 2.0,
                                  planInstruction(DiagnosisCode::PlanFaceSlide, up, along)));
    for (const char *up : kAxes)
        for (const char *along : kAxes)
            if (perpendicular(up, along))
                for (int sideways = 0; sideways < 2; ++sideways)
                    c.push_back(slide(
                        std::string("wedge under ") + up + ", " + along +
                            (sideways ? " along, leaning sideways" : " along, leaning forward"),
                        wedgePlacement(up, along, 45.0, sideways == 0), 150.0, 2.0,
                        planInstruction(sideways ? DiagnosisCode::PlanWedgeSlideSideways
                                                 : DiagnosisCode::PlanWedgeSlideForward,
                                        up, along)));
    return c;
}

std::vector<PlannedTrial> recommendedPlan()
{
    std::vector<PlannedTrial> plan;
    for (const char *up : kAxes)
        for (const char *along : kAxes)
            if (perpendicular(up, along))
                plan.push_back(slide(id("s", plan.size() + 1), facePlacement(up, along), 150.0, 2.0,
                                     planInstruction(DiagnosisCode::PlanFaceSlide, up, along)));
    // Wedge: each face on the wedge with two rail directions, the wedge leaning sideways, so
    // that gravity is shared by two fixture axes (every edge of the cube, both signs).
    const std::pair<const char *, const char *> wedge[12] = {
        {"+z", "+x"}, {"+z", "+y"}, {"-z", "+x"}, {"-z", "+y"}, {"+x", "+y"}, {"+x", "+z"},
        {"-x", "+y"}, {"-x", "+z"}, {"+y", "+z"}, {"+y", "+x"}, {"-y", "+z"}, {"-y", "+x"}};
    for (int rep = 0; rep < 2; ++rep)
        for (const auto &[up, along] : wedge) {
            const double angle = rep == 0 ? 45.0 : -45.0;
            plan.push_back(slide(id("s", plan.size() + 1), wedgePlacement(up, along, angle, false),
                                 150.0, 2.0,
                                 planInstruction(rep == 0 ? DiagnosisCode::PlanWedgeSlideLeft
                                                          : DiagnosisCode::PlanWedgeSlideRight,
                                                 up, along)));
        }
    // Static holds on the wedge, each a fresh mount: leaning forward, backward and sideways, so
    // that every cube edge is held with both signs. At a hand-built fixture's 0.3° the placement
    // error, not the sensor's noise, limits the calibration, and it averages down only with the
    // number of mounts (docs/accuracy.md): 12 holds gave a per-axis MSE of 1.6–2.0e-4 (m/s²)²
    // for an MPU-6050 at 0.3°, these 36 give 1.15–1.22e-4, for 24 more remounts of a 3 s hold each.
    struct Lean
    {
        double angle;
        bool aboutRailY;
        DiagnosisCode hold;
    };
    const Lean leans[3] = {{45.0, true, DiagnosisCode::PlanWedgeHoldForward},
                           {-45.0, true, DiagnosisCode::PlanWedgeHoldBackward},
                           {45.0, false, DiagnosisCode::PlanWedgeHoldSideways}};
    std::size_t holds = 0;
    for (const Lean &lean : leans)
        for (const auto &[up, along] : wedge) {
            PlannedTrial t;
            t.id = id("p", ++holds);
            t.kind = TrialKind::Static;
            t.placement = wedgePlacement(up, along, lean.angle, lean.aboutRailY);
            t.durationS = 3.0;
            t.instruction = planInstruction(lean.hold, up, along);
            plan.push_back(t);
        }
    return plan;
}

std::vector<PlannedTrial> dynamicPlan()
{
    std::vector<PlannedTrial> plan = recommendedPlan();
    for (PlannedTrial &t : plan)
        if (t.kind == TrialKind::Slide) {
            t.distanceMm = 300.0;
            t.durationS = 0.8;
            t.instruction = {DiagnosisCode::PlanBriskPush, {DiagnosisArg::cite(t.instruction)}, {}};
        }
    return plan;
}

bool planByName(const std::string &name, std::vector<PlannedTrial> &out)
{
    if (name == "recommended")
        out = recommendedPlan();
    else if (name == "faces")
        out = facesPlan();
    else if (name == "one-rail")
        out = oneRailPlan();
    else if (name == "dynamic")
        out = dynamicPlan();
    else
        return false;
    return true;
}

std::vector<std::string> planNames()
{
    return {"recommended", "faces", "one-rail", "dynamic"};
}

} // namespace accelcal
