#include "adapters/formats/mlp_json.h"

#include "adapters/formats/json_util.h"

#include <QJsonArray>

#include <cmath>

namespace accelcal {

using namespace json;
using nn::Index;
using nn::MatrixXd;
using nn::VectorXd;

namespace {

QJsonArray vectorToJson(const VectorXd &v)
{
    QJsonArray a;
    for (Index i = 0; i < v.size(); ++i)
        a.append(v(i));
    return a;
}

QJsonArray matrixToJson(const MatrixXd &m)
{
    QJsonArray rows;
    for (Index r = 0; r < m.rows(); ++r)
        rows.append(vectorToJson(m.row(r).transpose()));
    return rows;
}

QJsonArray intsToJson(const std::vector<int> &v)
{
    QJsonArray a;
    for (int x : v)
        a.append(x);
    return a;
}

VectorXd vectorFromJson(const QJsonArray &a, Index size, const Path &p)
{
    if (a.size() != size)
        p.fail("expected " + std::to_string(size) + " numbers, found " + std::to_string(a.size()));
    VectorXd v(size);
    for (Index i = 0; i < size; ++i)
        v(i) = numberAt(a, i, p);
    return v;
}

VectorXd requireVector(const QJsonObject &o, const QString &k, Index size, const Path &p)
{
    return vectorFromJson(requireArray(o, k, p), size, p.key(k));
}

MatrixXd requireMatrix(const QJsonObject &o, const QString &k, Index rows, Index cols,
                       const Path &p)
{
    const QJsonArray a = requireArray(o, k, p);
    const Path pk = p.key(k);
    if (a.size() != rows)
        pk.fail("expected " + std::to_string(rows) + " rows (" + std::to_string(rows) + "×" +
                std::to_string(cols) + "), found " + std::to_string(a.size()));
    MatrixXd m(rows, cols);
    for (Index r = 0; r < rows; ++r) {
        if (!a.at(r).isArray())
            pk.index(r).fail("expected a row of numbers, found " + typeName(a.at(r)).toStdString());
        m.row(r) = vectorFromJson(a.at(r).toArray(), cols, pk.index(r)).transpose();
    }
    return m;
}

int requireCount(const QJsonObject &o, const QString &k, const Path &p)
{
    const double v = requireNumber(o, k, p);
    if (v != std::floor(v) || v < 1 || v > 100000)
        p.key(k).fail("expected a whole number from 1 to 100000");
    return static_cast<int>(v);
}

std::vector<int> requireHidden(const QJsonObject &o, const Path &p)
{
    const QJsonArray a = requireArray(o, QStringLiteral("hidden"), p);
    const Path ph = p.key(QStringLiteral("hidden"));
    std::vector<int> h;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const double v = numberAt(a, i, ph);
        if (v != std::floor(v) || v < 1 || v > 100000)
            ph.index(i).fail("expected a whole number of units from 1 to 100000");
        h.push_back(static_cast<int>(v));
    }
    return h;
}

void requireWord(const QJsonObject &o, const QString &k, const QString &want, const Path &p)
{
    const QString s = requireString(o, k, p);
    if (s != want)
        p.key(k).fail("unsupported " + quoteInput(s.toStdString()) + " (this version knows '" +
                      want.toStdString() + "')");
}

nn::MinMax requireRange(const QJsonObject &o, const QString &prefix, Index size, const Path &p)
{
    nn::MinMax m{requireVector(o, prefix + QStringLiteral("_min"), size, p),
                 requireVector(o, prefix + QStringLiteral("_max"), size, p)};
    for (Index i = 0; i < size; ++i)
        if (m.xmin(i) > m.xmax(i))
            p.key(prefix + QStringLiteral("_min"))
                .index(i)
                .fail("minimum is larger than the maximum " + std::to_string(m.xmax(i)));
    return m;
}

nn::Mlp netFromJson(const QJsonObject &o, const Path &p)
{
    const QJsonObject arch = requireObject(o, QStringLiteral("architecture"), p);
    const Path pa = p.key(QStringLiteral("architecture"));
    const int inputs = requireCount(arch, QStringLiteral("inputs"), pa);
    const int outputs = requireCount(arch, QStringLiteral("outputs"), pa);
    const std::vector<int> hidden = requireHidden(arch, pa);
    requireWord(arch, QStringLiteral("hidden_activation"), QStringLiteral("tansig"), pa);
    requireWord(arch, QStringLiteral("output_activation"), QStringLiteral("linear"), pa);
    nn::Mlp net(inputs, hidden, outputs);

    const QJsonObject norm = requireObject(o, QStringLiteral("normalization"), p);
    const Path pn = p.key(QStringLiteral("normalization"));
    requireWord(norm, QStringLiteral("method"), QStringLiteral("mapminmax"), pn);
    const VectorXd range = requireVector(norm, QStringLiteral("range"), 2, pn);
    if (range(0) != -1.0 || range(1) != 1.0)
        pn.key(QStringLiteral("range")).fail("only the range [-1, 1] is supported");
    net.inputNorm = requireRange(norm, QStringLiteral("input"), inputs, pn);
    net.outputNorm = requireRange(norm, QStringLiteral("output"), outputs, pn);

    const QJsonArray la = requireArray(o, QStringLiteral("layers"), p);
    const Path pl = p.key(QStringLiteral("layers"));
    std::vector<nn::Layer> layers = net.layers();
    if (la.size() != static_cast<qsizetype>(layers.size()))
        pl.fail("expected " + std::to_string(layers.size()) + " layers (" +
                std::to_string(hidden.size()) + " hidden + output), found " +
                std::to_string(la.size()));
    for (std::size_t l = 0; l < layers.size(); ++l) {
        const auto li = static_cast<qsizetype>(l);
        if (!la.at(li).isObject())
            pl.index(li).fail("expected an object, found " + typeName(la.at(li)).toStdString());
        const QJsonObject lo = la.at(li).toObject();
        nn::Layer &L = layers[l];
        L.W = requireMatrix(lo, QStringLiteral("W"), L.W.rows(), L.W.cols(), pl.index(li));
        L.b = requireVector(lo, QStringLiteral("b"), L.b.size(), pl.index(li));
    }
    net.setLayers(std::move(layers));
    return net;
}

QJsonObject baseToJson(const SensorModel &m, const MlpBaseSource &src)
{
    return QJsonObject{{QStringLiteral("file"), src.file},
                       {QStringLiteral("created_utc"), src.createdUtc},
                       {QStringLiteral("sensor_id"), src.sensorId},
                       {QStringLiteral("model"), QString::fromStdString(toString(m.kind))},
                       {QStringLiteral("T"), json::toJson(m.T())},
                       {QStringLiteral("A"), json::toJson(m.A())},
                       {QStringLiteral("S"), json::toJson(m.S())},
                       {QStringLiteral("b"), json::toJson(m.b())}};
}

SensorModel baseFromJson(const QJsonObject &o, const Path &p, MlpBaseSource &src)
{
    src.file = o.value(QStringLiteral("file")).toString();
    src.createdUtc = o.value(QStringLiteral("created_utc")).toString();
    src.sensorId = o.value(QStringLiteral("sensor_id")).toString();
    const QString model = requireString(o, QStringLiteral("model"), p);
    ModelKind kind = ModelKind::Quadratic;
    if (!parseModelKind(model.toStdString(), kind))
        p.key(QStringLiteral("model"))
            .fail("unknown model " + quoteInput(model.toStdString()) +
                  " (expected linear or quadratic)");
    return SensorModel::fromBlocks(
        kind, requireMat3(o, QStringLiteral("T"), p), requireMat3(o, QStringLiteral("A"), p),
        requireMat3(o, QStringLiteral("S"), p), requireVec3(o, QStringLiteral("b"), p));
}

QJsonObject uncertaintyToJson(const nn::OutputUncertainty &u)
{
    QJsonObject o{
        {QStringLiteral("expanded_mps2"), vectorToJson(u.expanded)},
        {QStringLiteral("coverage_factor"), u.coverageFactor},
        {QStringLiteral("pairs"), u.pairs},
        {QStringLiteral("noise_removed"), u.noiseRemoved},
        {QStringLiteral("basis"),
         u.noiseRemoved
             ? QStringLiteral("held-out table pairs and blocks, their noise removed "
                              "(docs/physics.md eq. 3.4, 3.5)")
             : QStringLiteral("held-out table pairs, their noise not removed (no noise "
                              "estimate): an upper bound (docs/physics.md eq. 3.4, 3.5)")}};
    if (u.mse.size() == u.expanded.size() && u.mseSigma.size() == u.expanded.size()) {
        o[QStringLiteral("mse_mps2_2")] = vectorToJson(u.mse);
        o[QStringLiteral("mse_sigma_mps2_2")] = vectorToJson(u.mseSigma);
    }
    return o;
}

nn::OutputUncertainty uncertaintyFromJson(const QJsonObject &o, Index outputs, const Path &p)
{
    nn::OutputUncertainty u;
    u.expanded = requireVector(o, QStringLiteral("expanded_mps2"), outputs, p);
    for (Index i = 0; i < outputs; ++i)
        if (!(u.expanded(i) >= 0.0))
            p.key(QStringLiteral("expanded_mps2"))
                .index(i)
                .fail("an uncertainty must not be negative");
    u.coverageFactor = requireNumber(o, QStringLiteral("coverage_factor"), p);
    if (!(u.coverageFactor > 0.0))
        p.key(QStringLiteral("coverage_factor")).fail("expected a coverage factor above 0");
    const double pairs = requireNumber(o, QStringLiteral("pairs"), p);
    if (pairs != std::floor(pairs) || pairs < 0)
        p.key(QStringLiteral("pairs")).fail("expected a whole number of pairs");
    u.pairs = static_cast<long long>(pairs);
    u.noiseRemoved = optionalBool(o, QStringLiteral("noise_removed"), p, true);
    if (o.contains(QStringLiteral("mse_mps2_2")) &&
        o.contains(QStringLiteral("mse_sigma_mps2_2"))) {
        u.mse = requireVector(o, QStringLiteral("mse_mps2_2"), outputs, p);
        u.mseSigma = requireVector(o, QStringLiteral("mse_sigma_mps2_2"), outputs, p);
    }
    return u;
}

} // namespace

QJsonObject toJson(const MlpFile &f)
{
    const nn::Mlp &net = f.net;
    QJsonObject o;
    o[QStringLiteral("format")] = QStringLiteral("accelcal-mlp");
    o[QStringLiteral("version")] = kMlpVersion;
    o[QStringLiteral("kind")] =
        net.residual() ? QStringLiteral("residual") : QStringLiteral("plain");
    o[QStringLiteral("sensor")] =
        QJsonObject{{QStringLiteral("id"), f.sensorId}, {QStringLiteral("units"), f.units}};
    o[QStringLiteral("input")] = QStringLiteral("raw sensor output, device units");
    o[QStringLiteral("output")] =
        net.residual() ? QStringLiteral("correction added to the base's specific force, fixture "
                                        "frame, m/s^2")
                       : QStringLiteral("specific force, fixture frame, m/s^2");
    if (net.residual())
        o[QStringLiteral("base")] = baseToJson(*net.base(), f.baseSource);
    if (net.uncertainty)
        o[QStringLiteral("uncertainty")] = uncertaintyToJson(*net.uncertainty);
    o[QStringLiteral("architecture")] =
        QJsonObject{{QStringLiteral("inputs"), net.inputs()},
                    {QStringLiteral("hidden"), intsToJson(net.hidden())},
                    {QStringLiteral("outputs"), net.outputs()},
                    {QStringLiteral("hidden_activation"), QStringLiteral("tansig")},
                    {QStringLiteral("output_activation"), QStringLiteral("linear")}};
    o[QStringLiteral("normalization")] =
        QJsonObject{{QStringLiteral("method"), QStringLiteral("mapminmax")},
                    {QStringLiteral("range"), QJsonArray{-1, 1}},
                    {QStringLiteral("input_min"), vectorToJson(net.inputNorm.xmin)},
                    {QStringLiteral("input_max"), vectorToJson(net.inputNorm.xmax)},
                    {QStringLiteral("output_min"), vectorToJson(net.outputNorm.xmin)},
                    {QStringLiteral("output_max"), vectorToJson(net.outputNorm.xmax)}};
    QJsonArray layers;
    for (const nn::Layer &l : net.layers())
        layers.append(QJsonObject{{QStringLiteral("W"), matrixToJson(l.W)},
                                  {QStringLiteral("b"), vectorToJson(l.b)}});
    o[QStringLiteral("layers")] = layers;
    if (!f.training.isEmpty())
        o[QStringLiteral("training")] = f.training;
    o[QStringLiteral("created_utc")] = f.createdUtc;
    o[QStringLiteral("software")] = f.software;
    return o;
}

MlpFile mlpFromJson(const QJsonObject &o, const std::string &fileName)
{
    const Path p(fileName);
    checkFormat(o, QStringLiteral("accelcal-mlp"), kMlpVersion, p);
    MlpFile f;
    if (o.contains(QStringLiteral("sensor"))) {
        const QJsonObject s = requireObject(o, QStringLiteral("sensor"), p);
        f.sensorId = s.value(QStringLiteral("id")).toString();
        f.units = s.value(QStringLiteral("units")).toString();
    }
    f.net = netFromJson(o, p);
    const QString kind = o.contains(QStringLiteral("kind"))
                             ? requireString(o, QStringLiteral("kind"), p)
                             : QStringLiteral("plain"); // version 1
    if (kind == QLatin1String("residual")) {
        if (f.net.inputs() != 3 || f.net.outputs() != 3)
            p.key(QStringLiteral("kind"))
                .fail("a residual network maps 3 raw outputs to 3 corrections; this one maps " +
                      std::to_string(f.net.inputs()) + " to " + std::to_string(f.net.outputs()));
        f.net.setBase(baseFromJson(requireObject(o, QStringLiteral("base"), p),
                                   p.key(QStringLiteral("base")), f.baseSource));
    } else if (kind != QLatin1String("plain")) {
        p.key(QStringLiteral("kind"))
            .fail("unknown kind " + quoteInput(kind.toStdString()) +
                  " (expected plain or residual)");
    }
    if (o.contains(QStringLiteral("uncertainty")))
        f.net.uncertainty =
            uncertaintyFromJson(requireObject(o, QStringLiteral("uncertainty"), p), f.net.outputs(),
                                p.key(QStringLiteral("uncertainty")));
    if (o.contains(QStringLiteral("training")))
        f.training = requireObject(o, QStringLiteral("training"), p);
    f.createdUtc = o.value(QStringLiteral("created_utc")).toString();
    f.software = o.value(QStringLiteral("software")).toString();
    return f;
}

MlpFile readMlpFile(const QString &fileName)
{
    return mlpFromJson(readObjectFile(fileName), fileName.toStdString());
}

bool writeMlpFile(const QString &fileName, const MlpFile &f, QString &error)
{
    if (!f.net.weights().allFinite() || !f.net.inputNorm.xmin.allFinite() ||
        !f.net.inputNorm.xmax.allFinite() || !f.net.outputNorm.xmin.allFinite() ||
        !f.net.outputNorm.xmax.allFinite() || (f.net.base() && !f.net.base()->theta.allFinite()) ||
        (f.net.uncertainty && !f.net.uncertainty->expanded.allFinite())) {
        error =
            fileName + QStringLiteral(": refusing to write non-finite weights or normalisation");
        return false;
    }
    return writeObjectFile(fileName, toJson(f), error);
}

bool parseHiddenLayers(const QString &text, std::vector<int> &hidden)
{
    hidden.clear();
    for (const QString &part : text.split(QLatin1Char(','))) {
        bool ok = false;
        const int v = part.trimmed().toInt(&ok);
        if (!ok || v < 1 || v > 1000)
            return false;
        hidden.push_back(v);
    }
    return !hidden.empty() && hidden.size() <= 8;
}

} // namespace accelcal
