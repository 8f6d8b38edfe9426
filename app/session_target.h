#pragma once
/// \file session_target.h
/// The precision target of a session on the command line (`fit --target-u`, `plan --session`):
/// the option, and where the session stands against it (assessSession(),
/// core/usecase/session_design.h) as text and JSON.

#include "core/usecase/session_design.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

namespace accelcal::cli {

/// --target-u MG.
QCommandLineOption targetUOption();
/// Reads --target-u into `target` (left at the part's default, 0, when not given). False with
/// `error` when it is not a number above 0 mg.
bool readTarget(const QCommandLineParser &p, SessionTarget &target, QString &error);
/// "target: U(k=2) ≤ 5 mg at 1 g in the worst orientation (the mpu6050 default: 10 % of its
/// ±50 mg zero-g tolerance)", and the progress line, and for Continue the best next trials with
/// the U expected after each (`top` of them).
QString progressText(const SessionProgress &p, const SessionInfo &info, bool targetGiven, int top);
/// {"state", "target_u_mg", "target_given", "u_mg", "floor_mg", "model_floor_mg", "trials",
///  "recorded_s", "summary", "advice", "next": [{"kind", "instruction", "expected_u_mg",
///  "gain"}]} (mg = 1e-3 g of the session; absent numbers when not known).
QJsonObject progressJson(const SessionProgress &p, const SessionInfo &info, bool targetGiven,
                         int top);

} // namespace accelcal::cli
