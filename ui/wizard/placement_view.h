#pragma once
/// \file placement_view.h
/// A generated picture of a placement: the rail (x to the right, the direction the caliper
/// distance is measured), the fixture cube rotated by R (fixture → rail), its visible faces
/// labelled with the fixture axis they face, the face that points up highlighted, and the
/// fixture's axes drawn as arrows. Any R works, so wedge poses are drawn as they are.

#include "core/model/session.h"

#include <QWidget>

namespace accelcal::ui {

class PlacementView : public QWidget
{
    Q_OBJECT
public:
    explicit PlacementView(QWidget *parent = nullptr);
    void setPlacement(const Placement &placement, TrialKind kind);
    QSize sizeHint() const override { return {320, 240}; }
    QSize minimumSizeHint() const override { return {220, 170}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    Placement m_placement;
    TrialKind m_kind = TrialKind::Slide;
};

/// "face +z up, axis +x along the rail" or, for a tilted pose, the fixture axes nearest to up
/// and along with their angles.
QString describePlacement(const Placement &placement);

} // namespace accelcal::ui
