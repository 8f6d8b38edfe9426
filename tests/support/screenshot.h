#pragma once
// Screenshots of the GUI tests: <build>/screenshots/<name>.png (scripts/screenshots copies the
// README's from there).
#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QString>
#include <QTest>
#include <QWidget>

namespace accelcal::guitest {

/// Largest PNG a screenshot may be (the README's pictures stay small).
constexpr qint64 kMaxScreenshotBytes = 200 * 1024;

/// <build>/screenshots, created on first use.
inline QString screenshotDir()
{
    const QString d = QDir(QStringLiteral(ACCELCAL_TEST_TMP "/../../screenshots")).absolutePath();
    QDir().mkpath(d);
    return d;
}

/// `image` as PNG bytes.
inline QByteArray pngBytes(const QImage &image)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

/// Lets pending layouts and paints settle, then saves `w` as <screenshotDir>/<name>.png, at full
/// resolution; over kMaxScreenshotBytes (dense charts) with a 256-colour palette, undithered.
/// Returns the file written (empty if saving failed).
inline QString screenshot(QWidget *w, const QString &name)
{
    QTest::qWait(50);
    const QImage image = w->grab().toImage();
    QByteArray png = pngBytes(image);
    if (png.size() > kMaxScreenshotBytes)
        png = pngBytes(
            image.convertToFormat(QImage::Format_Indexed8, Qt::ThresholdDither | Qt::AvoidDither));
    const QString file = QDir(screenshotDir()).filePath(name + QStringLiteral(".png"));
    QFile out(file);
    return out.open(QIODevice::WriteOnly) && out.write(png) == png.size() ? file : QString();
}

} // namespace accelcal::guitest
