#include "ui/wizard/placement_view.h"

#include "core/model/constants.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>

namespace accelcal::ui {

namespace {
const QColor kAxisColor[3] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                              QColor(0x1f, 0x77, 0xb4)};

/// Rail frame → view frame: turned about z by the azimuth, then tipped by the elevation;
/// view x is to the right, z up, y into the picture.
Mat3 viewMatrix()
{
    const double az = -30.0 * kPi / 180.0, el = 20.0 * kPi / 180.0;
    Mat3 rz, rx;
    rz << std::cos(az), -std::sin(az), 0, std::sin(az), std::cos(az), 0, 0, 0, 1;
    rx << 1, 0, 0, 0, std::cos(el), -std::sin(el), 0, std::sin(el), std::cos(el);
    return rx * rz;
}

QString axisName(int axis, double sign)
{
    return QString(sign > 0 ? QLatin1Char('+') : QLatin1Char('-')) + QLatin1Char("xyz"[axis]);
}

/// `axis` ("+x") between left-to-right marks (U+200E): inside right-to-left text the sign
/// would otherwise take the paragraph's direction and show on the other side ("x+").
QString isolated(const QString &axis)
{
    return QChar(0x200E) + axis + QChar(0x200E);
}

} // namespace

QString describePlacement(const Placement &p)
{
    if (!p.up.empty() && !p.along.empty())
        return PlacementView::tr("face %1 up, axis %2 along the rail")
            .arg(isolated(QString::fromStdString(p.up)), isolated(QString::fromStdString(p.along)));
    // Tilted: the fixture axis closest to up (rail z) and to along (rail x), with the angle.
    auto nearest = [&](int railAxis, double &angleDeg) {
        int best = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(p.R(railAxis, k)) > std::abs(p.R(railAxis, best)))
                best = k;
        angleDeg = std::acos(std::min(1.0, std::abs(p.R(railAxis, best)))) * 180.0 / kPi;
        return isolated(axisName(best, p.R(railAxis, best)));
    };
    double upAngle = 0.0, alongAngle = 0.0;
    const QString up = nearest(2, upAngle), along = nearest(0, alongAngle);
    return PlacementView::tr("tilted: face %1 up (%2° off), axis %3 along the rail (%4° off)")
        .arg(up)
        .arg(upAngle, 0, 'f', 0)
        .arg(along)
        .arg(alongAngle, 0, 'f', 0);
}

PlacementView::PlacementView(QWidget *parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setToolTip(tr("How to mount the fixture: the highlighted face points up, the rail runs "
                  "left to right (the caliper distance is measured to the right)"));
}

void PlacementView::setPlacement(const Placement &placement, TrialKind kind)
{
    m_placement = placement;
    m_kind = kind;
    update();
}

void PlacementView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(0xfa, 0xfa, 0xf7));
    // The drawing's labels ("+z", "rail +x") are not running text: left to right in every
    // language, or a right-to-left layout shows "z+". The caption follows the widget.
    p.setLayoutDirection(Qt::LeftToRight);
    const Mat3 V = viewMatrix();
    const double scale = std::min(width(), height()) * 0.22;
    const QPointF centre(width() * 0.5, height() * 0.52);
    auto project = [&](const Vec3 &rail) {
        const Vec3 v = V * rail;
        return QPointF(centre.x() + v.x() * scale, centre.y() - v.z() * scale);
    };
    // The rail: two bars along x under the carriage, with the two stops.
    p.setPen(QPen(QColor(0x55, 0x55, 0x55), 2));
    for (double y : {-0.45, 0.45})
        p.drawLine(project(Vec3(-2.6, y, -1.05)), project(Vec3(2.6, y, -1.05)));
    p.setBrush(QColor(0x88, 0x88, 0x88));
    for (double x : {-2.6, 2.6}) {
        QPolygonF stop;
        for (const Vec3 &c :
             {Vec3(x, -0.6, -1.05), Vec3(x, 0.6, -1.05), Vec3(x, 0.6, -0.6), Vec3(x, -0.6, -0.6)})
            stop << project(c);
        p.drawPolygon(stop);
    }
    // Rail direction arrow.
    p.setPen(QPen(Qt::black, 2));
    const QPointF a0 = project(Vec3(-1.6, -1.25, -1.05)), a1 = project(Vec3(1.6, -1.25, -1.05));
    p.drawLine(a0, a1);
    const QPointF dir = (a1 - a0) / std::hypot((a1 - a0).x(), (a1 - a0).y());
    const QPointF nrm(-dir.y(), dir.x());
    p.setBrush(Qt::black);
    p.drawPolygon(QPolygonF{a1, a1 - dir * 10 + nrm * 5, a1 - dir * 10 - nrm * 5});
    p.drawText(a1 + QPointF(6, 14), tr("rail +x"));

    // The fixture cube: visible faces (outward normal towards the viewer, view −y).
    const Mat3 &R = m_placement.R;
    int upFace = 0;
    double upBest = -2.0;
    for (int f = 0; f < 6; ++f) {
        const Vec3 n = R.col(f / 2) * (f % 2 ? -1.0 : 1.0);
        if (n.z() > upBest) {
            upBest = n.z();
            upFace = f;
        }
    }
    QFont bold = font();
    bold.setBold(true);
    for (int f = 0; f < 6; ++f) {
        const int axis = f / 2;
        const double sign = f % 2 ? -1.0 : 1.0;
        const Vec3 n = R.col(axis) * sign;
        if ((V * n).y() >= 0.0)
            continue;
        const Vec3 u = R.col((axis + 1) % 3), w = R.col((axis + 2) % 3);
        QPolygonF face;
        for (const auto &[a, b] :
             std::array<std::pair<double, double>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}})
            face << project((n + a * u + b * w) * 0.8);
        const double light = 0.55 + 0.45 * std::max(0.0, -(V * n).y());
        QColor c = f == upFace ? QColor(0xff, 0xd2, 0x4d) : QColor(0xc8, 0xd4, 0xe3);
        c = c.darker(static_cast<int>(100.0 / light));
        p.setPen(QPen(QColor(0x33, 0x33, 0x33), 1.5));
        p.setBrush(c);
        p.drawPolygon(face);
        p.setFont(bold);
        p.setPen(kAxisColor[axis].darker(130));
        const QPointF mid = project(n * 0.8 - (u + w) * 0.4); // clear of the axis arrow
        p.drawText(QRectF(mid - QPointF(20, 10), QSizeF(40, 20)), Qt::AlignCenter,
                   axisName(axis, sign));
    }
    // The fixture axes as arrows from the centre.
    p.setFont(font());
    for (int k = 0; k < 3; ++k) {
        const QPointF o = project(Vec3::Zero()), e = project(R.col(k) * 1.55);
        p.setPen(QPen(kAxisColor[k], 2.5));
        p.drawLine(project(R.col(k) * 0.8), e);
        p.drawText(e + QPointF(4, -4), QStringLiteral("%1").arg(QLatin1Char("xyz"[k])));
        (void)o;
    }
    // Caption.
    p.setLayoutDirection(layoutDirection());
    p.setPen(Qt::black);
    p.setFont(bold);
    const QString what =
        m_kind == TrialKind::Slide ? tr("slide along the rail") : tr("hold still (no slide)");
    p.drawText(QRectF(6, 4, width() - 12, 40), Qt::AlignLeft | Qt::TextWordWrap,
               describePlacement(m_placement) + QStringLiteral(" — ") + what);
}

} // namespace accelcal::ui
