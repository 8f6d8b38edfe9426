<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>Certificate</name>
    <message>
        <source>%1 up, %2 along the rail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>up %1, along %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accelerometer calibration certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw output units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 per g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificate issued</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (coefficients made by %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Environment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor was mounted in a fixture in the placements listed below. Static trials observe gravity; slides along the rail between two rests, measured with a caliper, observe the scale along the rail through the double integral of the acceleration. The model f = T·E + A·E12 + S·E2 + b (E raw output, E12 = [ExEy, EyEz, EzEx], E2 = [Ex², Ey², Ez²], f specific force in m/s², fixture frame) is fitted by weighted least squares; uncertainties are 1σ from the covariance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static residual (RMS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Displacement residual (RMS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>χ²/dof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 degrees of freedom)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixture precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1° (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated from the data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: refitting this session does not determine the model (%1); the residuals below are of that attempt.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: the coefficients differ from a refit of this session by up to %1σ (they were made with other options or data); the residuals below are of the refit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flagged: over %1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>static</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Caliper (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static |r| (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Displ. r (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Norm. r</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ± %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (raw units → m/s², fixture frame), ± 1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The coefficients file gives no uncertainties.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T: scale and misalignment (m/s² per unit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A: cross-product terms (m/s² per unit²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S: quadratic terms (m/s² per unit²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear model: A and S are zero.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>b: bias (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bias</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the trials do not determine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These trials determine every parameter of the model that was fitted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What to add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification against the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session has no verification run; this certificate contains no comparison with a table.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference %1: %2 samples from %3 s to %4 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> MLP model: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE x (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE y (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE z (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS x (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS y (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS z (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration certificate %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AccelCal calibration certificate · sensor %1 · page %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide calibration vs table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP vs table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide calibration vs MLP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>table reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ChartText</name>
    <message>
        <source>Residual per trial: no trial was used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normalised residual per trial (%1σ flags a trial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>static</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flag threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>√(χ²/rows)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification run, axis %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f%1 (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trials %1 to %2, in the order of the trial table</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
