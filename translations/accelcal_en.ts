<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>AnalysisChartText</name>
    <message>
        <source>Training loss: not trained yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training loss (normalised MSE)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>training</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>epoch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE (normalised)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP against table reference, R = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP against table reference: R undefined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicted = reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicted (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allan deviation: no span chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overlapping Allan deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>axis %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>white noise N/√τ (x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>τ (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ(τ) (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No recording loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Recording with %n static interval(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>E%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>static</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>along the rail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>integrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motion detected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation type="unfinished"></translation>
    </message>
</context>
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
    <message>
        <source>No noise floor: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a noise model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 table tilt holds (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 static trials (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise floor: the MSE that the sensor&apos;s noise alone gives, F = mean over the run of diag(J·Σ·Jᵀ), J = ∂f/∂E (≈ T·diag(σ²)·Tᵀ), Σ the raw per-sample noise measured on %1 (σ = %2, %3, %4 raw units). MSE − F (± 1σ) is the calibration error with the noise removed; it may be negative within the noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor x (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor y (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor z (m/s²)²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was exported with --force although it is not a valid calibration: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refitting %1 with the model of %2 gives no valid calibration: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: refused: not a valid calibration: %2 (nothing was written)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 1σ come from the coefficients file&apos;s σ without their correlations (refitting the session did not give this model).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No uncertainties: the coefficients file gives none.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results in datasheet units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expanded uncertainty (k = 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range covered: %1–%2 °C, the temperature of the rests used. The coefficients file has no thermal compensation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range covered: not known (temperature not recorded). The coefficients file has no thermal compensation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range covered: %1–%2 °C, with the thermal compensation of the coefficients file (order %3, reference temperature %4 °C): f = (f_ref − d(ΔT)) / (1 + s(ΔT)), ΔT = clamp(T, %1 °C, %2 °C) − %4 °C, d and s polynomials in ΔT without a constant term. Outside the range it was fitted over, the compensation is clamped to its ends. Coefficients per output axis (fixture frame), ± 1σ (k = 1); mg = 10⁻³ g.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zero-g drift d%1 (mg/%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensitivity drift s%1 (ppm/%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficient (± 1σ)</source>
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
<context>
    <name>DatasheetText</name>
    <message>
        <source>%1 ± %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>±%1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure (± 1σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Datasheet limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Datasheet figures: not available.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Datasheet figures per sensor axis, with the limits of the %1 datasheet. Cross-axis to j: what the axis reads per g along fixture axis j, as a misalignment angle and in % (definitions: docs/physics.md §6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Datasheet figures per sensor axis. Cross-axis to j: what the axis reads per g along fixture axis j, as a misalignment angle and in % (definitions: docs/physics.md §6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (outside)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensitivity (LSB/g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deviation from nominal %1 (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zero-g offset (counts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zero-g offset (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2, %3 mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-axis to %1: mrad (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nonlinearity (µg/g²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Non-orthogonality (90° minus the angle between two sensor axes): xy %1, yz %2, zx %3 mrad.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session names no known part (sensor.part), so there are no datasheet limits to compare with.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, axis %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every figure is inside the %1 datasheet&apos;s limits.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OUTSIDE THE %1 DATASHEET: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A part far outside its datasheet usually means a wiring or range-setting mistake.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open %1: permission denied (or the port is in use). Add yourself to the serial-port group and log in again: sudo usermod -aG dialout $USER</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open %1: no such device (is it plugged in? typed paths such as /dev/pts/N or symlinks are accepted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>UncertaintyText</name>
    <message>
        <source>&lt;%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixture placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>caliper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide integration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexplained scatter (χ²/dof scaling)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameters (not split by source)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature of the rests used: temperature not recorded (the samples have no temp_c column), so the range of temperature over which U holds is not known.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature of the rests used: %1–%2 °C (mean %3 °C); U holds over this range.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity (mg; budget: % of u_c²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No expanded uncertainty can be stated: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expanded uncertainty of the calibrated output per fixture axis: U = %1·u_c (GUM, k = %1, about 95 % coverage), from the parameter covariance and the model error, worst and RMS over %2 orientations; mg = 10⁻³ g with g = %3 m/s². U covers the calibration, not the noise of the reading itself. Budget: each source&apos;s share of u_c² at 1 g.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a valid calibration: %1. These figures are for information only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U (k = %1) at 1 g, worst</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U (k = %1) at 1 g, RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over the session&apos;s %1–%2 g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over the session&apos;s range (no trial data: 1 g only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U (k = %1) %2, worst</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U (k = %1) %2, RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Budget at 1 g: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One raw sample&apos;s noise, 1σ (not in U)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U (k = %1) of a single-sample reading, worst</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A reading made from one raw sample also carries the sensor&apos;s noise, which U leaves out: how much of it remains depends on the rate and averaging of the readings, not on the calibration.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal</name>
    <message>
        <source>Calibrate a three-axis accelerometer with a rail, a caliper and gravity.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use this ini file for the settings.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::ReplaySource</name>
    <message>
        <source>replay of %1 at %2× real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of %1 as fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SerialSource</name>
    <message>
        <source>serial %1 at %2 baud</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SerialWorker</name>
    <message>
        <source>cannot configure %1 (%2 baud): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>device clock in %1 (detected: %2 ticks per second of arrival time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2; the port was closed, reopening every %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: reconnected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SessionStore</name>
    <message>
        <source>%1: cannot create the session folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already holds a session; choose an empty folder or resume it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot move the previous recording aside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SimSource</name>
    <message>
        <source>simulated sensor plugged in again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated sensor unplugged: no data for %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waiting for the simulated sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated sensor at %1 Hz, %2× real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated sensor at %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::CalibrationWizard</name>
    <message>
        <source>AccelCal — calibrate a sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; &amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::CertificateRunner</name>
    <message>
        <source>Calibration certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ConnectionPanel</name>
    <message>
        <source>Simulated sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the samples come from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the source and start streaming (or stop it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A listed port, or type any path (/dev/pts/N, a symlink)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>↻</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>detect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit of the device&apos;s timestamp column; detect: from how fast the timestamps advance as the samples arrive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all ports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also list the legacy ttyS ports, which most PCs have whether or not a device is connected to them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bits per second; any positive rate may be typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text, columns detected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text, columns given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Binary frames (A5 5A, CRC-16)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the device prints samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field indices of t, ex, ey, ez (t = -1: no timestamp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>milliseconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>microseconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal sample rate; needed only without device timestamps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;olumns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Time unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A samples CSV (t,ex,ey,ez) recorded earlier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples (*.csv *.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed relative to real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F&amp;ile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sp&amp;eed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate of the simulated sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated time per real second (1 = real time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which simulated sensor (its errors are drawn from this seed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R&amp;ate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spee&amp;d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;eed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose a serial port or type its path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the baud rate must be a positive whole number, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>columns: give four field indices for t, ex, ey, ez, e.g. &apos;0 1 2 3&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose the recording to replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which part is simulated: noise, offsets, sensitivity and cross-axis errors from its datasheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gentle: smooth slides of 0.8 to 3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>brisk: fast pushes of 0.4 to 0.8 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rough: vibration, a knock at the stop, tremor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan: exactly the planned slide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the simulated hand performs the slides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;nsor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown simulated sensor or operator</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ExportPage</name>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the coefficients. The session folder already holds the manifest and the samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where to write the coefficients JSON (format v1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the file now (Finish does it too)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Coefficients file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>there is no determined fit to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration ce&amp;rtificate (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the coefficients if not done yet, then write the calibration certificate of this session (as accelcal report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing the certificate %1 …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificate written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate is still being written; Finish when it is done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session: %1
To reproduce the fit from the files: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written %1.
The session %2 is complete; %3 gives the same coefficients.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export an&amp;yway (not a valid calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the coefficients although the fit is refused, as accelcal fit --force: the file and the certificate then say NOT A VALID CALIBRATION on their first line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refused: not a valid calibration: %1 Nothing was written to %2. Redo the trials named on the fit page, or tick “Export anyway (not a valid calibration)”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NOT A VALID CALIBRATION: written with “Export anyway”; the file says so on its first line.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a valid calibration: nothing is written unless “Export anyway (not a valid calibration)” below is ticked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo first: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export refused: not a valid calibration (why: above). Nothing was written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::FitPage</name>
    <message>
        <source> mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A precision target: the largest expanded uncertainty U (k = 2) at 1 g the calibration may have to be exported, in milli-g (accelcal fit --require-u). None: a consistent calibration is exported with its U, whatever it is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Target U:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration fitted to the recorded trials, with 1σ uncertainties.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T row x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T row y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T row z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A row x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A row y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A row z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S row x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S row y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S row z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>b</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients in raw units (T: m/s² per unit, b: m/s²) ± 1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normalised residual per trial (flagged above 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How well each trial agrees with the fit; flagged trials in red</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials whose residual exceeds 3σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo flagged trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go back and record the selected flagged trial again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting %1 trials from %2 …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>done in %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
rejected %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model: %1, %2 trials used, condition %3; static rms %4 m/s², displacement rms %5 mm, χ²/dof %6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NOT DETERMINED: %1 Nothing can be exported yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: residual %2σ — redo it or check the caliper reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trial is flagged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undetermined: %1 — %2; %3
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add next (%1): %2
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every parameter of the model is determined by the trials.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trial number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>normalised residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Uncertain fixture (joint mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adds a gravity-norm row at every rest and the slides&apos; displacement magnitudes, which do not depend on how well the fixture is placed, and states the fixture&apos;s precision as a prior instead of estimating it; reports how much the result depends on it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How well the fixture places the sensor: 1σ per axis, in degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixture precision:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint mode, fixture prior %1°: %2 norm rows, %3 orientation rows, %4 slide rows; gravity-norm rms %5 m/s².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: disagrees with the other trials — redo it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NOT A VALID CALIBRATION: the export page will not write it unless you tick “Export anyway (not a valid calibration)”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo first: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration in the units of the sensor&apos;s datasheet, per sensor axis, ± 1σ; red: outside the part&apos;s datasheet limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Datasheet units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ra&amp;w coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>richest determined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>linear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quadratic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which model to fit (accelcal fit --model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R&amp;obust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Down-weight trials with large residuals (accelcal fit --robust)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The caliper&apos;s resolution, used as its 1σ (accelcal fit --caliper-resolution)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none: each rest&apos;s own variance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A noise model from accelcal noise --json (raw units): the rest means&apos; and integrals&apos; σ come from it (accelcal fit --noise)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Caliper 1σ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Noise model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise model (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not fitted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No datasheet figures: the fit is not determined.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The expanded uncertainty (k = 2, GUM) of the calibrated output per fixture axis, in mg, from the parameter covariance and the model error; the budget: each source&apos;s share of u_c² at 1 g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Uncertainty (k = 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No expanded uncertainty: the fit is not determined.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: x %2 mg, y %3 mg, z %4 mg.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expanded uncertainty U (k = %5) at 1 g, worst: x %1 mg, y %2 mg, z %3 mg. %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::LiveChart</name>
    <message>
        <source>Live sensor output; the newest sample is at the right edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length of the time window shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the view; acquisition and recording go on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixed &amp;Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a fixed Y range instead of autoscaling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower end of the fixed Y range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper end of the fixed Y range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated, m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated, g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw sensor output, or calibrated specific force when coefficients are loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the current view as a PNG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest detected from the data (windowed variance against the rest noise)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics of the visible window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific force (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>specific force (g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>still for %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>settling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the view as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s before the newest sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The x axis counts back from the newest sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>newest sample at device time %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor&apos;s temperature as it reports it, and whether the loaded calibration holds there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor at %1 °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>temperature not reported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>— outside %1–%2 °C, where the calibration holds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::MainWindow</name>
    <message>
        <source>Only %1 of %2 samples kept (%3): check the baud rate, the format and the columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only %1 of %2 samples kept: %3 lines rejected as time jumps; check the Time unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only %1 of %2 samples kept: %3 lines rejected as time jumps; the timestamps look like %4 (set Time unit to %4, or to detect)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>microseconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>milliseconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AccelCal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Live monitor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Table verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Static calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the slide-trial wizard (Ctrl+K)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Load coefficients…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show calibrated output in the live monitor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples per second over the last second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bytes per second against what the baud rate can carry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lines or frames skipped by the parser</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaps in the device time (lost samples, reconnects)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the samples are being recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 B/s%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — near the baud limit!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 B/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bad lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording %1 (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — reconnecting automatically…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconnected at %1; recording goes on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The source failed: connect again from the connection panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume the unfinished session?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session in %1 was not finished (the application was closed or crashed). Resume it? Every completed trial is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot resume %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration ce&amp;rtificate (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the calibration certificate of the session in view (as accelcal report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to certify on this page yet: open a session and its slide calibration (coefficients) first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is fitted yet: finish the trials and the fit in the calibration wizard; its Export page writes the certificate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is fitted yet: calibrate a sensor first (Calibrate…), or open a session and its coefficients on the Table verification page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing the certificate %1 …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificate written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T&amp;hermal</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::PlacementView</name>
    <message>
        <source>face %1 up, axis %2 along the rail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tilted: face %1 up (%2° off), axis %3 along the rail (%4° off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How to mount the fixture: the highlighted face points up, the rail runs left to right (the caliper distance is measured to the right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rail +x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slide along the rail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hold still (no slide)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::PlanPage</name>
    <message>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trials AccelCal recommends, in order. Select one to see how the fixture is mounted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned trials; ✔ marks the ones recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v of %m trials recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placements that would add the most information now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next best placements (appears once trials are recorded):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next best placements (computing…):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next best placements: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next best placements: the trials so far determine the model; continue with the plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next best placements:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2 (gain %3)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::SessionPage</name>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which sensor, where, and where to keep the recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. MPU6050-0042</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An identifier for the sensor; it goes into every file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Units of the raw output the device prints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal raw units per g (from the data sheet); seeds the fit and the plausibility check of caliper readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local gravity; or compute it from latitude and altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Geodetic latitude of the lab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height of the lab above sea level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compute g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set gravity from latitude and altitude (international gravity formula with free-air correction)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature of the sensor during the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recommended (84 trials: faces, wedge slides, wedge holds)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dynamic (recommended with brisk pushes: full quadratic model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Six faces held still (classic, linear model only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One rail direction (6 slides: a quick check, not a calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which trials to perform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session is written here as it runs (samples and manifest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor &amp;id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Nominal scale (per g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Latitude, altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a sensor first (the connection panel of the main window).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown plan &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The part, if it is one AccelCal knows: the fit and the certificate compare the results with its datasheet limits. Choosing one sets its nominal scale.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pa&amp;rt</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::StaticIntervalModel</name>
    <message>
        <source>%1 (rest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Begin (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature (°C)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::StaticPage</name>
    <message>
        <source>Recording and static intervals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording with an initial rest and many static poses.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No recording loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Detect intervals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Initial rest:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Window:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold × &amp;q99:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shortest &amp;pose:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Move edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Begin:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;End:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity-norm fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bias (4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale and bias (6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear (9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quadratic (not determined)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Huber</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xport coefficients…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allan deviation of the se&amp;lected span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robust &amp;loss:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gravity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 holds only %2 samples: too short for static detection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 samples, %3 s to %4 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot detect static intervals: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n static interval(s) detected.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The interval&apos;s begin (%1 s) must be before its end (%2 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s to %2 s holds fewer than 2 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s to %2 s overlaps interval %3 (%4 s to %5 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an interval to move its edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval %1 now spans %2 s to %3 s (%4 samples).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval %1 added (%2 samples).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an interval to remove.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval %1 removed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The intervals changed: fit again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity norms cannot determine the quadratic model: use the linear model, or add known-orientation and slide trials (accelcal fit).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 poses, %2 distinct orientations (%3 needed): enough for this model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not enough poses (%1 distinct orientations of %2 needed): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not determined.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fit was refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 model: residual RMS %2 m/s² over %3 poses (uncalibrated spread %4 m/s²), condition %5, %6 iterations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no fit to export: fit first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the coefficients: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a static interval for the Allan deviation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval %1 holds %2 samples; the Allan deviation needs at least 8.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot compute the Allan deviation: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval %1 (%2 s): white-noise density %3, %4, %5 raw/√Hz; bias instability %6, %7, %8 raw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allan deviation of interval %1 computed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It cannot be cross-validated yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export an&amp;yway (not a valid calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the coefficients although the fit is refused; the file then says NOT A VALID CALIBRATION on its first line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a valid calibration: %1. Export is refused; redo those poses, or tick “Export anyway” to write it marked as not valid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused: not a valid calibration: %1. Nothing was written to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written to %1, marked NOT A VALID CALIBRATION.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::TablePage</name>
    <message>
        <source>Open a session with table experiments (simulate one with &quot;accelcal simulate --table&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slide &amp;coefficients…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;network…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No session loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP training</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Units per hidden layer, comma-separated (tansig layers).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Levenberg–Marquardt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GD with momentum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every k-th table sample is used so at most this many are.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight decay ρ: training minimises (1 − ρ)·MSE + ρ·mean squared weight, which keeps the network smooth between the table experiments. 0: plain MSE.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Hidden layers:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Trainer:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;pochs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Max samples:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Regularization ρ:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Train</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ca&amp;ncel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export network (JSON)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export table (CSV)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel the training before opening another session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session has no usable table data: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 table samples, verification run of %3 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session loaded, with problems: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the coefficients: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slide calibration %1 loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel the training before opening a network.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the network: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Network %1 loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown trainer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hidden layers &quot;%1&quot;: give 1 to 8 comma-separated unit counts from 1 to 1000, e.g. 50,50.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a session with table experiments first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only %1 table samples: at least 10 are needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training %1 weights on %2 samples…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling after the current epoch…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training cancelled after %1 epochs (%2 s); the network keeps the best weights so far, from epoch %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trained: %1 after %2 epochs (best %3), %4 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no network to export: train one first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the network: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Network written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is nothing to export: load a session with a verification run and a calibration or network.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session manifest (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open slide calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP model (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trained on the table verification page, not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the table: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ThermalPage</name>
    <message>
        <source>the calibration to compensate (coefficients JSON)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sensor lying still while it warms or cools (samples CSV with temp_c)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open s&amp;oak…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chosen by cross-validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Polynomial order in (T − T_ref); each order needs 5 °C of swing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>also the sensitivity drift (needs each axis up and down)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save coefficients…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soak recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples (*.csv *.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save coefficients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibrated at %1–%2 °C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this calibration does not record its temperature: the soak&apos;s mean becomes the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples with temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no temperature column: record the soak from a sensor that reports its temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a calibration and a soak recording first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drift over the soak (RMS): x %1, y %2, z %3 mg; left after compensation: x %4, y %5, z %6 mg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted: order %1 over %2–%3 °C from %4 still stretch(es). Save the coefficients to use the compensation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor temperature (°C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drift of the calibrated output (mg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 block means</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to save: fit first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::TrialPage</name>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mount the fixture as drawn, then follow the prompts. Enter starts a trial and accepts the caliper reading.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Green after at least 1 s of rest, detected from the data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulator performs the steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With the built-in simulated sensor: mount the pose and push the carriage automatically</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fixture is mounted as drawn: start watching for rest (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>enter reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The distance the carriage moved, read from the caliper (1 to 2000 mm, 0.01 mm resolution); Enter accepts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accept reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the trial with this caliper reading (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Use anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the reading although it disagrees with the motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo this trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard what was recorded for this trial and start it again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Caliper</source>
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
        <source>Distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials recorded so far; select one to redo or delete it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;do selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the selected trial again (it is replaced when the new one is accepted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>De&amp;lete selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected trial from the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 planned trials recorded, %3 deleted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All planned trials are recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Next to fit the calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 (%2 of %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mount: %1. Put the carriage against the left stop, then press Start. You will slide it to the right stop in about %2 s (%3 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mount: %1. Press Start, then hold still for %2 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Start (Enter) when the fixture is mounted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor is connected: connect one in the main window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data flow again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waiting for data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STILL  (%1 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>settling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MOVING</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples were lost during this trial (the connection dropped); it has to be redone. Every other trial is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slide now: push the carriage smoothly to the right stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sliding…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still at the stop…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor connection was lost: reconnecting automatically…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor connection failed; connect it again in the main window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The connection was lost during this trial; redo it when the data flow again. Every other trial is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconnected: data flow again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Start (Enter) to redo it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>good</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>still, noise %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>poor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This trial&apos;s data did not show rest → one slide → rest (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulator&apos;s caliper reads %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the caliper and type the distance (motion integrated with the nominal scale: about %1 mm). Quality: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the caliper reading: from %1 to %2 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm is far from the %2 mm the motion suggests. Check the reading: Use anyway, or Redo the trial.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (reading confirmed despite the mismatch)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor was not still throughout (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save the trial: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 saved (%2). </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not delete the trial: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(resumed)</source>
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
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No data from the sensor for %1 s: check the cable and the connection. The trial goes on when data arrive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Still waiting for rest: make sure nothing touches the fixture or the rail.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No slide detected yet: push the carriage to the right stop, or Redo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The motion goes on: let the carriage rest against the stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last slide as the fit sees it: rests, the motion detected and the window integrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: end speed %2 % of peak (noise alone: up to %3 %), sideways %4 % (up to %5 %), noise %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 as the fit sees it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1: not rest → one slide → rest</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>accelcal::ui::VerificationView</name>
    <message>
        <source>Training loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Regression</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise floor x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise floor y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise floor z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MSE − floor z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS z</source>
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
        <source>MSE, noise floor and MSE − floor (± 1σ) in (m/s²)², RMS in m/s², on the verification run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification run against the table (paper Table 1): MSE in (m/s²)², RMS in m/s², correlation R per axis and pooled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slide calibration vs table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MLP vs table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slide calibration vs MLP</source>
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
    <message>
        <source>%1 ± %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No noise floor: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a noise model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 table tilt holds (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 static trials (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise floor: the MSE the sensor&apos;s noise alone gives, raw σ %1, %2, %3 %4 per sample measured on %5, through the calibration&apos;s Jacobian (≈ T·diag(σ²)·Tᵀ). MSE − floor (± 1σ) is the calibration error; it may be negative within the noise.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
