#pragma once
// Whether a Persian text still holds an English sentence (issue 30): what is left of Latin
// script once the units, symbols and names that stay Latin in every language are taken out.
#include <QAbstractButton>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <QTabWidget>
#include <QTableWidget>

#include <algorithm>

namespace accelcal::guitest {

/// `text` without `names` (trial ids, file names) and without what may stay Latin in a Persian
/// sentence (units and symbols, the product's name); what is left of Latin script, word by word
/// (one letter alone is a symbol: x, y, z, g, U, k, T, b).
inline QStringList latinWordsLeft(QString text, const QStringList &names = {})
{
    for (const QString &n : names)
        if (!n.isEmpty())
            text.remove(n);
    for (const char *kept : {"χ²/dof", "m/s²", "u_c²", "mg", "AccelCal", "RMS", "1σ", "mounts",
                             "E12", "E2", "Ex", "Ey", "Ez", "°C", "rms", "T_xx", "T_yy", "T_zz"})
        text.remove(QString::fromUtf8(kept));
    QStringList left;
    for (const QString &w :
         text.split(QRegularExpression(QStringLiteral("[^A-Za-z]+")), Qt::SkipEmptyParts))
        if (w.size() > 1)
            left << w;
    return left;
}

/// The Latin digits left in a Persian `text` once `names` (file names, ids) and the symbols that
/// keep theirs (E12, E2, u_c²; digits inside a Latin name: mpu6050, f01, PX4) are taken out:
/// each run of digits with what surrounds it, so a failure shows where it is. Persian numbers
/// are ۰–۹.
inline QStringList latinDigitsLeft(QString text, const QStringList &names = {})
{
    for (const QString &n : names)
        if (!n.isEmpty())
            text.remove(n);
    for (const char *kept : {"E12", "E2", "u_c²", "T_xx", "T_yy", "T_zz"})
        text.remove(QString::fromUtf8(kept));
    QStringList left;
    // Digits that belong to a Latin name stay: mpu6050, PX4, f01, acc_1G, CRC-16.
    const QRegularExpression run(
        QStringLiteral("(?<![A-Za-z_0-9-])(?<![A-Za-z]-)[0-9]+(?![A-Za-z_0-9])"));
    for (auto it = run.globalMatch(text); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        left << text.mid(std::max<qsizetype>(0, m.capturedStart() - 12), m.capturedLength() + 24);
    }
    return left;
}

/// What a user reads on `w` as it is shown: the visible labels, buttons, group titles, tab
/// names, progress texts and the cells and headers of its tables.
inline QStringList visibleTexts(QWidget *w)
{
    QStringList texts;
    const auto add = [&texts](const QString &t) {
        if (!t.isEmpty())
            texts << t;
    };
    for (QLabel *l : w->findChildren<QLabel *>())
        if (l->isVisibleTo(w))
            add(l->text());
    for (QAbstractButton *b : w->findChildren<QAbstractButton *>())
        if (b->isVisibleTo(w))
            add(b->text());
    for (QGroupBox *g : w->findChildren<QGroupBox *>())
        if (g->isVisibleTo(w))
            add(g->title());
    for (QTabWidget *t : w->findChildren<QTabWidget *>())
        if (t->isVisibleTo(w))
            for (int i = 0; i < t->count(); ++i)
                add(t->tabText(i));
    for (QProgressBar *p : w->findChildren<QProgressBar *>())
        if (p->isVisibleTo(w) && p->isTextVisible())
            add(p->text());
    for (QTableWidget *t : w->findChildren<QTableWidget *>()) {
        if (!t->isVisibleTo(w))
            continue;
        for (int c = 0; c < t->columnCount(); ++c)
            if (const QTableWidgetItem *h = t->horizontalHeaderItem(c))
                add(h->text());
        for (int r = 0; r < t->rowCount(); ++r)
            for (int c = 0; c < t->columnCount(); ++c)
                if (const QTableWidgetItem *i = t->item(r, c))
                    add(i->text());
    }
    return texts;
}

} // namespace accelcal::guitest
