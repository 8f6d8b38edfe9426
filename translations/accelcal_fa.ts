<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fa" sourcelanguage="en">
<context>
    <name>AnalysisChartText</name>
    <message>
        <source>Training loss: not trained yet</source>
        <translation>اتلاف آموزش: هنوز آموزش داده نشده</translation>
    </message>
    <message>
        <source>Training loss (normalised MSE)</source>
        <translation>اتلاف آموزش (MSE نرمال‌شده)</translation>
    </message>
    <message>
        <source>training</source>
        <translation>آموزش</translation>
    </message>
    <message>
        <source>validation</source>
        <translation>اعتبارسنجی</translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>دوره (epoch)</translation>
    </message>
    <message>
        <source>MSE (normalised)</source>
        <translation>MSE (نرمال‌شده)</translation>
    </message>
    <message>
        <source>MLP against table reference, R = %1</source>
        <translation>MLP در برابر مرجع میز، R = %L1</translation>
    </message>
    <message>
        <source>MLP against table reference: R undefined</source>
        <translation>MLP در برابر مرجع میز: R تعریف‌نشده</translation>
    </message>
    <message>
        <source>f%1</source>
        <translation>f%L1</translation>
    </message>
    <message>
        <source>predicted = reference</source>
        <translation>پیش‌بینی = مرجع</translation>
    </message>
    <message>
        <source>reference (m/s²)</source>
        <translation>مرجع (m/s²)</translation>
    </message>
    <message>
        <source>predicted (m/s²)</source>
        <translation>پیش‌بینی (m/s²)</translation>
    </message>
    <message>
        <source>Allan deviation: no span chosen</source>
        <translation>انحراف آلن: هیچ بازه‌ای انتخاب نشده</translation>
    </message>
    <message>
        <source>Overlapping Allan deviation</source>
        <translation>انحراف آلن هم‌پوشان</translation>
    </message>
    <message>
        <source>axis %1</source>
        <translation>محور %L1</translation>
    </message>
    <message>
        <source>white noise N/√τ (x)</source>
        <translation>نویز سفید N/√τ (x)</translation>
    </message>
    <message>
        <source>τ (s)</source>
        <translation>τ (s)</translation>
    </message>
    <message>
        <source>σ(τ) (%1)</source>
        <translation>σ(τ) (%L1)</translation>
    </message>
    <message>
        <source>No recording loaded</source>
        <translation>هیچ ضبطی بارگذاری نشده</translation>
    </message>
    <message numerus="yes">
        <source>Recording with %n static interval(s)</source>
        <translation>
            <numerusform>ضبط با %Ln بازهٔ ایستا</numerusform>
        </translation>
    </message>
    <message>
        <source>E%1</source>
        <translation>E%L1</translation>
    </message>
    <message>
        <source>static</source>
        <translation>ایستا</translation>
    </message>
    <message>
        <source>selected</source>
        <translation>انتخاب‌شده</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>زمان (s)</translation>
    </message>
    <message>
        <source>raw output</source>
        <translation>خروجی خام</translation>
    </message>
    <message>
        <source>along the rail</source>
        <translation>در امتداد ریل</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>سکون</translation>
    </message>
    <message>
        <source>integrated</source>
        <translation>انتگرال‌گیری‌شده</translation>
    </message>
    <message>
        <source>motion detected</source>
        <translation>حرکت آشکارشده</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
</context>
<context>
    <name>Certificate</name>
    <message>
        <source>%1, %2, %3</source>
        <translation>%L1، %L2، %L3</translation>
    </message>
    <message>
        <source> It is a residual network: it corrects the 30-parameter calibration it was trained on.</source>
        <translation> این یک شبکهٔ باقی‌مانده است: کالیبراسیون ۳۰ پارامتری‌ای را که روی آن آموزش دیده اصلاح می‌کند.</translation>
    </message>
    <message>
        <source> Its expanded uncertainty (k = %1) is %2 m/s² on x, y, z, from %3 held-out table pairs with their noise removed.</source>
        <translation> عدم‌قطعیت بسط‌یافتهٔ آن (k = %L1) روی x، y، z برابر %L2 m/s² است، از %L3 جفت کنارگذاشتهٔ میز پس از کنار گذاشتن نوفهٔ آن‌ها.</translation>
    </message>
    <message>
        <source> Its expanded uncertainty (k = %1) is at most %2 m/s² on x, y, z, from %3 held-out table pairs with their noise in it.</source>
        <translation> عدم‌قطعیت بسط‌یافتهٔ آن (k = %L1) روی x، y، z حداکثر %L2 m/s² است، از %L3 جفت کنارگذاشتهٔ میز که نوفهٔ آن‌ها در آن مانده است.</translation>
    </message>
    <message>
        <source> The slide calibration's is %1 m/s² (worst at 1 g).</source>
        <translation> عدم‌قطعیت کالیبراسیون لغزشی %L1 m/s² است (بدترین در ۱ g).</translation>
    </message>
    <message>
        <source>Recommended model: the slide calibration (30 parameters). The MLP's %1 is at or below it on every axis, but the MLP states no uncertainty (its file is from before AccelCal stated one); it is shown for comparison and is not recommended.</source>
        <translation>مدل پیشنهادی: کالیبراسیون لغزشی (۳۰ پارامتر). %L1 MLP در همهٔ محورها برابر با آن یا کمتر از آن است، اما MLP عدم‌قطعیتی اعلام نمی‌کند (پروندهٔ آن از پیش از آن است که AccelCal عدم‌قطعیت را اعلام کند)؛ برای مقایسه نشان داده شده و پیشنهاد نمی‌شود.</translation>
    </message>
    <message>
        <source>Change since the previous calibration</source>
        <translation>تغییر از کالیبراسیون پیشین</translation>
    </message>
    <message>
        <source>%1 up, %2 along the rail</source>
        <translation>%L1 رو به بالا، %L2 در امتداد ریل</translation>
    </message>
    <message>
        <source>up %1, along %2</source>
        <translation>بالا %L1، امتداد %L2</translation>
    </message>
    <message>
        <source>Accelerometer calibration certificate</source>
        <translation>گواهی کالیبراسیون شتاب‌سنج</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>حسگر</translation>
    </message>
    <message>
        <source>Raw output units</source>
        <translation>یکای خروجی خام</translation>
    </message>
    <message>
        <source>Nominal scale</source>
        <translation>ضریب مقیاس اسمی</translation>
    </message>
    <message>
        <source>%1 %2 per g</source>
        <translation>%L1 %L2 بر g</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>داده نشده</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>تاریخ کالیبراسیون</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>نرم‌افزار</translation>
    </message>
    <message>
        <source>%1 (coefficients made by %2)</source>
        <translation>%L1 (ضرایب ساختهٔ %L2)</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>نشست</translation>
    </message>
    <message>
        <source>Coefficients</source>
        <translation>ضرایب</translation>
    </message>
    <message>
        <source>Local gravity</source>
        <translation>گرانش محلی</translation>
    </message>
    <message>
        <source>%1 m/s²</source>
        <translation>%L1 m/s²</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>دما</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>روش</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>مدل</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>برازش</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>ثبت نشده</translation>
    </message>
    <message>
        <source>Trials used</source>
        <translation>آزمون‌های به‌کاررفته</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%L1 از %L2</translation>
    </message>
    <message>
        <source>Static residual (RMS)</source>
        <translation>باقی‌ماندهٔ ایستا (RMS)</translation>
    </message>
    <message>
        <source>Displacement residual (RMS)</source>
        <translation>باقی‌ماندهٔ جابه‌جایی (RMS)</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%L1 میلی‌متر</translation>
    </message>
    <message>
        <source>χ²/dof</source>
        <translation>χ² بر درجهٔ آزادی</translation>
    </message>
    <message>
        <source>%1 (%2 degrees of freedom)</source>
        <translation>%L1 (%L2 درجهٔ آزادی)</translation>
    </message>
    <message>
        <source>Fixture precision</source>
        <translation>دقت نگهدارنده</translation>
    </message>
    <message>
        <source>%1° (%2)</source>
        <translation>%L1° (%L2)</translation>
    </message>
    <message>
        <source>estimated from the data</source>
        <translation>برآوردشده از داده‌ها</translation>
    </message>
    <message>
        <source>given</source>
        <translation>داده‌شده</translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation>برازش نشده</translation>
    </message>
    <message>
        <source>flagged: over %1σ</source>
        <translation>علامت‌خورده: بیش از %L1σ</translation>
    </message>
    <message>
        <source>used</source>
        <translation>به‌کاررفته</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>ردشده: %L1</translation>
    </message>
    <message>
        <source>slide</source>
        <translation>لغزش</translation>
    </message>
    <message>
        <source>static</source>
        <translation>ایستا</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%L1 – %L2</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>آزمون</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>نوع</translation>
    </message>
    <message>
        <source>Placement</source>
        <translation>وضعیت نصب</translation>
    </message>
    <message>
        <source>Window (s)</source>
        <translation>بازهٔ زمانی (s)</translation>
    </message>
    <message>
        <source>Caliper (mm)</source>
        <translation>کولیس (mm)</translation>
    </message>
    <message>
        <source>Static |r| (m/s²)</source>
        <translation>|r| ایستا (m/s²)</translation>
    </message>
    <message>
        <source>Displ. r (mm)</source>
        <translation>r جابه‌جایی (mm)</translation>
    </message>
    <message>
        <source>Norm. r</source>
        <translation>r بهنجار</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>وضعیت</translation>
    </message>
    <message>
        <source>%1 ± %2</source>
        <translation>%L1 ± %L2</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>خروجی</translation>
    </message>
    <message>
        <source>The coefficients file gives no uncertainties.</source>
        <translation>پروندهٔ ضرایب عدم‌قطعیتی ندارد.</translation>
    </message>
    <message>
        <source>T: scale and misalignment (m/s² per unit)</source>
        <translation>T: مقیاس و ناهم‌راستایی (m/s² بر یکا)</translation>
    </message>
    <message>
        <source>A: cross-product terms (m/s² per unit²)</source>
        <translation>A: جمله‌های حاصل‌ضرب متقاطع (m/s² بر یکا²)</translation>
    </message>
    <message>
        <source>S: quadratic terms (m/s² per unit²)</source>
        <translation>S: جمله‌های درجهٔ دوم (m/s² بر یکا²)</translation>
    </message>
    <message>
        <source>Linear model: A and S are zero.</source>
        <translation>مدل خطی: A و S صفرند.</translation>
    </message>
    <message>
        <source>b: bias (m/s²)</source>
        <translation>b: بایاس (m/s²)</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>بایاس</translation>
    </message>
    <message>
        <source>What the trials do not determine</source>
        <translation>آنچه آزمون‌ها تعیین نمی‌کنند</translation>
    </message>
    <message>
        <source>These trials determine every parameter of the model that was fitted.</source>
        <translation>این آزمون‌ها همهٔ پارامترهای مدل برازش‌شده را تعیین می‌کنند.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>پارامترها</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>چرا</translation>
    </message>
    <message>
        <source>What to add</source>
        <translation>چه باید افزود</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>توجه: %L1</translation>
    </message>
    <message>
        <source>Verification against the table</source>
        <translation>راستی‌آزمایی با میز</translation>
    </message>
    <message>
        <source>The session has no verification run; this certificate contains no comparison with a table.</source>
        <translation>این نشست اجرای راستی‌آزمایی ندارد؛ این گواهی مقایسه‌ای با میز در بر ندارد.</translation>
    </message>
    <message>
        <source>Reference %1: %2 samples from %3 s to %4 s.</source>
        <translation>مرجع %L1: %L2 نمونه از %L3 ثانیه تا %L4 ثانیه.</translation>
    </message>
    <message>
        <source> MLP model: %1.</source>
        <translation> مدل MLP: %L1.</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>مقایسه</translation>
    </message>
    <message>
        <source>MSE x (m/s²)²</source>
        <translation>MSE x (m/s²)²</translation>
    </message>
    <message>
        <source>MSE y (m/s²)²</source>
        <translation>MSE y (m/s²)²</translation>
    </message>
    <message>
        <source>MSE z (m/s²)²</source>
        <translation>MSE z (m/s²)²</translation>
    </message>
    <message>
        <source>RMS x (m/s²)</source>
        <translation>RMS x (m/s²)</translation>
    </message>
    <message>
        <source>RMS y (m/s²)</source>
        <translation>RMS y (m/s²)</translation>
    </message>
    <message>
        <source>RMS z (m/s²)</source>
        <translation>RMS z (m/s²)</translation>
    </message>
    <message>
        <source>R x</source>
        <translation>R x</translation>
    </message>
    <message>
        <source>R y</source>
        <translation>R y</translation>
    </message>
    <message>
        <source>R z</source>
        <translation>R z</translation>
    </message>
    <message>
        <source>R all</source>
        <translation>R کل</translation>
    </message>
    <message>
        <source>Calibration certificate %1</source>
        <translation>گواهی کالیبراسیون %L1</translation>
    </message>
    <message>
        <source>slide calibration vs table</source>
        <translation>کالیبراسیون لغزشی در برابر میز</translation>
    </message>
    <message>
        <source>MLP vs table</source>
        <translation>MLP در برابر میز</translation>
    </message>
    <message>
        <source>slide calibration vs MLP</source>
        <translation>کالیبراسیون لغزشی در برابر MLP</translation>
    </message>
    <message>
        <source>table reference</source>
        <translation>مرجع میز</translation>
    </message>
    <message>
        <source>slide calibration</source>
        <translation>کالیبراسیون لغزشی</translation>
    </message>
    <message>
        <source>MLP</source>
        <translation>MLP</translation>
    </message>
    <message>
        <source>No noise floor: %1</source>
        <translation>کف نوفه در دست نیست: %L1</translation>
    </message>
    <message>
        <source>a noise model</source>
        <translation>یک مدل نوفه</translation>
    </message>
    <message>
        <source>%1 table tilt holds (%2 samples)</source>
        <translation>%L1 توقف میز در زاویهٔ ثابت (%L2 نمونه)</translation>
    </message>
    <message>
        <source>%1 static trials (%2 samples)</source>
        <translation>%L1 آزمون ایستا (%L2 نمونه)</translation>
    </message>
    <message>
        <source>Noise floor: the MSE that the sensor&apos;s noise alone gives, F = mean over the run of diag(J·Σ·Jᵀ), J = ∂f/∂E (≈ T·diag(σ²)·Tᵀ), Σ the raw per-sample noise measured on %1 (σ = %2, %3, %4 raw units). MSE − F (± 1σ) is the calibration error with the noise removed; it may be negative within the noise.</source>
        <translation>کف نوفه: MSE ای که نوفهٔ حسگر به‌تنهایی پدید می‌آورد، F = میانگین diag(J·Σ·Jᵀ) روی اجرا، J = ∂f/∂E (≈ T·diag(σ²)·Tᵀ)، Σ نوفهٔ خام هر نمونه که روی %L1 اندازه‌گیری شده است (σ = %L2، %L3، %L4 یکای خام). MSE − F (± ۱σ) خطای کالیبراسیون پس از کنار گذاشتن نوفه است؛ در حد نوفه ممکن است منفی شود.</translation>
    </message>
    <message>
        <source>Floor x (m/s²)²</source>
        <translation>کف x (m/s²)²</translation>
    </message>
    <message>
        <source>Floor y (m/s²)²</source>
        <translation>کف y (m/s²)²</translation>
    </message>
    <message>
        <source>Floor z (m/s²)²</source>
        <translation>کف z (m/s²)²</translation>
    </message>
    <message>
        <source>MSE − floor x</source>
        <translation>MSE − کف x</translation>
    </message>
    <message>
        <source>MSE − floor y</source>
        <translation>MSE − کف y</translation>
    </message>
    <message>
        <source>MSE − floor z</source>
        <translation>MSE − کف z</translation>
    </message>
    <message>
        <source>%1 was exported with --force although it is not a valid calibration: %2</source>
        <translation>%L1 با --force صادر شده است، هرچند کالیبراسیون معتبری نیست: %L2</translation>
    </message>
    <message>
        <source>refitting %1 with the model of %2 gives no valid calibration: %3</source>
        <translation>برازش دوبارهٔ %L1 با مدل %L2 کالیبراسیون معتبری نمی‌دهد: %L3</translation>
    </message>
    <message>
        <source>%1: refused: not a valid calibration: %2 (nothing was written)</source>
        <translation>%L1: رد شد: کالیبراسیون معتبری نیست: %L2 (چیزی نوشته نشد)</translation>
    </message>
    <message>
        <source>The 1σ come from the coefficients file&apos;s σ without their correlations (refitting the session did not give this model).</source>
        <translation>مقادیر ۱σ از σ فایل ضرایب و بدون همبستگی‌های آن‌ها آمده‌اند (برازش دوبارهٔ جلسه این مدل را نداد).</translation>
    </message>
    <message>
        <source>No uncertainties: the coefficients file gives none.</source>
        <translation>بدون عدم‌قطعیت: فایل ضرایب عدم‌قطعیتی نمی‌دهد.</translation>
    </message>
    <message>
        <source>Temperature range</source>
        <translation>بازهٔ دما</translation>
    </message>
    <message>
        <source>Range covered: %1–%2 °C, the temperature of the rests used. The coefficients file has no thermal compensation.</source>
        <translation>بازهٔ پوشش‌داده‌شده: %L1–%L2 °C، دمای حالت‌های سکونِ به‌کاررفته. پروندهٔ ضرایب جبران‌سازی دمایی ندارد.</translation>
    </message>
    <message>
        <source>Range covered: not known (temperature not recorded). The coefficients file has no thermal compensation.</source>
        <translation>بازهٔ پوشش‌داده‌شده: نامعلوم (دما ثبت نشده است). پروندهٔ ضرایب جبران‌سازی دمایی ندارد.</translation>
    </message>
    <message>
        <source>Range covered: %1–%2 °C, with the thermal compensation of the coefficients file (order %3, reference temperature %4 °C): f = (f_ref − d(ΔT)) / (1 + s(ΔT)), ΔT = clamp(T, %1 °C, %2 °C) − %4 °C, d and s polynomials in ΔT without a constant term. Outside the range it was fitted over, the compensation is clamped to its ends. Coefficients per output axis (fixture frame), ± 1σ (k = 1); mg = 10⁻³ g.</source>
        <translation>بازهٔ پوشش‌داده‌شده: %L1–%L2 °C، با جبران‌سازی دمایی پروندهٔ ضرایب (مرتبهٔ %L3، دمای مرجع %L4 °C): f = (f_ref − d(ΔT)) / (۱ + s(ΔT))، ΔT = clamp(T, %L1 °C, %L2 °C) − %L4 °C، که در آن d و s چندجمله‌ای‌هایی از ΔT بدون جملهٔ ثابت‌اند. بیرون از بازه‌ای که جبران‌سازی بر آن برازش شده است، مقدار آن به دو سر بازه محدود می‌شود. ضرایب برای هر محور خروجی (چارچوب نگهدارنده)، ± ۱σ (k = ۱)؛ mg = ۱۰⁻³ g.</translation>
    </message>
    <message>
        <source>Zero-g drift d%1 (mg/%2)</source>
        <translation>رانش صفر g، d%L1 (mg/%L2)</translation>
    </message>
    <message>
        <source>Sensitivity drift s%1 (ppm/%2)</source>
        <translation>رانش حساسیت، s%L1 (ppm/%L2)</translation>
    </message>
    <message>
        <source>Coefficient (± 1σ)</source>
        <translation>ضریب (± ۱σ)</translation>
    </message>
    <message>
        <source>error above the noise floor</source>
        <translation>خطای بالاتر از کف نویز</translation>
    </message>
    <message>
        <source>mean squared error</source>
        <translation>میانگین مربع خطا</translation>
    </message>
    <message>
        <source>Recommended model: the MLP. Its %1 is at or below the slide calibration&apos;s on every axis of the verification run.</source>
        <translation>مدل پیشنهادی: MLP. %L1 آن در همهٔ محورهای اجرای راستی‌آزمایی برابر با کالیبراسیون لغزشی یا کمتر از آن است.</translation>
    </message>
    <message>
        <source>Recommended model: the slide calibration (30 parameters). The MLP&apos;s %1 is at or below it on %2 of 3 axes only; the MLP is shown for comparison and is not recommended.</source>
        <translation>مدل پیشنهادی: کالیبراسیون لغزشی (۳۰ پارامتر). %L1 MLP تنها در %L2 محور از ۳ محور برابر با آن یا کمتر از آن است؛ MLP برای مقایسه نشان داده شده و پیشنهاد نمی‌شود.</translation>
    </message>
    <message>
        <source>%1 UTC</source>
        <translation>%L1 به وقت UTC</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>ذکر نشده</translation>
    </message>
    <message>
        <source>%1 °C as stated for the session (the sensor&apos;s temperature was not recorded)</source>
        <translation>%L1 °C، چنان‌که برای نشست اعلام شده است (دمای حسگر ثبت نشده است)</translation>
    </message>
    <message>
        <source>%1–%2 °C measured by the sensor over the rests used (mean %3 °C); %4 °C stated for the session</source>
        <translation>%L1 تا %L2 °C، اندازه‌گیری‌شده با خود حسگر در سکون‌های به‌کاررفته (میانگین %L3 °C)؛ %L4 °C اعلام‌شده برای نشست</translation>
    </message>
    <message>
        <source>Certificate number</source>
        <translation>شمارهٔ گواهی</translation>
    </message>
    <message>
        <source>Issued</source>
        <translation>تاریخ صدور</translation>
    </message>
    <message>
        <source>Item calibrated</source>
        <translation>وسیلهٔ کالیبره‌شده</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>قطعه</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>کالیبراسیون</translation>
    </message>
    <message>
        <source>Laboratory</source>
        <translation>آزمایشگاه</translation>
    </message>
    <message>
        <source>%1 fit of the %2 model to %3 of %4 trials in a fixture (see Method)</source>
        <translation>برازش %L1 مدل %L2 بر %L3 از %L4 آزمون در نگهدارنده (بنگرید به «روش»)</translation>
    </message>
    <message>
        <source>Result (k = %1)</source>
        <translation>نتیجه (k = %L1)</translation>
    </message>
    <message>
        <source>Expanded uncertainty of the calibrated output</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ خروجی کالیبره‌شده</translation>
    </message>
    <message>
        <source>Per fixture axis, of the calibrated specific force at 1 g, worst and RMS over %1 orientations, in mg; it covers the calibration, not the noise of a single reading (budget: Expanded uncertainty and its budget).</source>
        <translation>برای هر محور نگهدارنده، از نیروی ویژهٔ کالیبره‌شده در ۱ g، بدترین مقدار و RMS روی %L1 جهت‌گیری، بر حسب mg؛ کالیبراسیون را پوشش می‌دهد، نه نوفهٔ یک خوانش تنها را (بودجه: «عدم‌قطعیت بسط‌یافته و بودجهٔ آن»).</translation>
    </message>
    <message>
        <source>Quantity (mg)</source>
        <translation>کمیت (mg)</translation>
    </message>
    <message>
        <source>Statement of conformity</source>
        <translation>بیانیهٔ انطباق</translation>
    </message>
    <message>
        <source>Name, signature and date</source>
        <translation>نام، امضا و تاریخ</translation>
    </message>
    <message>
        <source>Performed by</source>
        <translation>انجام‌دهنده</translation>
    </message>
    <message>
        <source>Approved by</source>
        <translation>تأییدکننده</translation>
    </message>
    <message>
        <source>The sensor was mounted in a fixture and calibrated against gravity and a measured displacement. In each static trial it rests in a known placement and senses gravity; in each slide it is moved along a rail between two rests over a distance measured with a caliper, which fixes its scale along the rail. One model of the sensor, f = T·E + A·E12 + S·E2 + b (E the raw output, E12 = [ExEy, EyEz, EzEx], E2 = [Ex², Ey², Ez²], f the specific force in m/s² in the fixture&apos;s frame), is fitted to all trials by weighted least squares. The figures of page 1 are computed from that model; their standard uncertainties are propagated from the covariance of its parameters, and U = k·u. The trials, the coefficients and their residuals are in Annex A.</source>
        <translation>حسگر در یک نگهدارنده نصب و در برابر گرانش و یک جابه‌جایی اندازه‌گیری‌شده کالیبره شد. در هر آزمون ایستا حسگر در وضعیتی معلوم ساکن است و گرانش را حس می‌کند؛ در هر لغزش، میان دو سکون و به اندازهٔ مسافتی که با کولیس اندازه‌گیری شده است، در امتداد ریل جابه‌جا می‌شود و این مسافت ضریب مقیاس آن را در امتداد ریل تعیین می‌کند. یک مدل از حسگر، f = T·E + A·E12 + S·E2 + b (E خروجی خام، E12 = [ExEy, EyEz, EzEx]، E2 = [Ex², Ey², Ez²]، f نیروی ویژه بر حسب m/s² در چارچوب نگهدارنده)، با کمترین مربعات وزن‌دار بر همهٔ آزمون‌ها برازش می‌شود. کمیت‌های صفحهٔ ۱ از همین مدل محاسبه شده‌اند؛ عدم‌قطعیت استاندارد آن‌ها از کوواریانس پارامترهای مدل منتشر شده و U = k·u است. آزمون‌ها، ضرایب و باقی‌مانده‌های آن‌ها در پیوست الف آمده‌اند.</translation>
    </message>
    <message>
        <source>Note: refitting this session does not determine the model (%1); the residuals in Annex A are of that attempt.</source>
        <translation>توجه: برازش دوبارهٔ این نشست مدل را تعیین نمی‌کند (%L1)؛ باقی‌مانده‌های پیوست الف مربوط به همان تلاش‌اند.</translation>
    </message>
    <message>
        <source>Note: the coefficients differ from a refit of this session by up to %1σ (they were made with other options or data); the residuals in Annex A are of the refit.</source>
        <translation>توجه: ضرایب تا %L1σ با برازش دوبارهٔ این نشست تفاوت دارند (با گزینه‌ها یا داده‌های دیگری ساخته شده‌اند)؛ باقی‌مانده‌های پیوست الف مربوط به برازش دوباره‌اند.</translation>
    </message>
    <message>
        <source>A.3 Trials</source>
        <translation>الف.۳ آزمون‌ها</translation>
    </message>
    <message>
        <source>A.1 Coefficients (raw units → m/s², fixture frame), ± 1σ</source>
        <translation>الف.۱ ضرایب (یکای خام ← m/s²، چارچوب نگهدارنده)، ± ۱σ</translation>
    </message>
    <message>
        <source>Condition number of the fit: %1.</source>
        <translation>عدد حالت برازش: %L1.</translation>
    </message>
    <message>
        <source>A.2 Datasheet figures, ± 1σ</source>
        <translation>الف.۲ کمیت‌های برگهٔ مشخصات، ± ۱σ</translation>
    </message>
    <message>
        <source>Expanded uncertainty and its budget</source>
        <translation>عدم‌قطعیت بسط‌یافته و بودجهٔ آن</translation>
    </message>
    <message>
        <source>A.4 Notes of the model selection</source>
        <translation>الف.۴ یادداشت‌های انتخاب مدل</translation>
    </message>
    <message>
        <source>How the fit chose the parameters it determines. A model error named here is a threshold of that choice, not an error of the calibrated output: that is U, on page 1.</source>
        <translation>اینکه برازش پارامترهایی را که تعیین می‌کند چگونه برگزید. خطای مدلی که اینجا نام برده می‌شود آستانهٔ همین انتخاب است، نه خطای خروجی کالیبره‌شده: آن خطا U است، در صفحهٔ ۱.</translation>
    </message>
    <message>
        <source>Calibration certificate %1 · page %2 of %3</source>
        <translation>گواهی کالیبراسیون %L1 · صفحهٔ %L2 از %L3</translation>
    </message>
    <message>
        <source>Calibration certificate %1 · page %2</source>
        <translation>گواهی کالیبراسیون %L1 · صفحهٔ %L2</translation>
    </message>
    <message>
        <source>Annex A — trial data</source>
        <translation>پیوست الف — داده‌های آزمون‌ها</translation>
    </message>
    <message>
        <source>End of certificate %1.</source>
        <translation>پایان گواهی %L1.</translation>
    </message>
</context>
<context>
    <name>ChangeWords</name>
    <message>
        <source>sensitivity</source>
        <translation>حساسیت</translation>
    </message>
    <message>
        <source>sensitivity deviation</source>
        <translation>انحراف حساسیت</translation>
    </message>
    <message>
        <source>zero-g offset</source>
        <translation>آفست صفر-g</translation>
    </message>
    <message>
        <source>cross-axis</source>
        <translation>محور متقاطع</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>غیرخطی بودن</translation>
    </message>
    <message>
        <source>not significant</source>
        <translation>معنادار نیست</translation>
    </message>
    <message>
        <source>possibly changed</source>
        <translation>شاید تغییر کرده</translation>
    </message>
    <message>
        <source>the part has changed</source>
        <translation>قطعه تغییر کرده است</translation>
    </message>
    <message>
        <source>The calibration history holds no earlier calibration of %1.</source>
        <translation>در تاریخچهٔ کالیبراسیون، کالیبراسیون پیشینی از %L1 نیست.</translation>
    </message>
    <message>
        <source>%1, made %2</source>
        <translation>%L1، ساخته‌شده در %L2</translation>
    </message>
    <message>
        <source>The previous calibration of %1 (%2) cannot be compared with this one: %3</source>
        <translation>کالیبراسیون پیشین %L1 (%L2) با این یکی مقایسه‌پذیر نیست: %L3</translation>
    </message>
    <message>
        <source>Compared with the previous calibration of %1 (%2): each change is this calibration minus the previous one ± the 1σ of the change; below 2σ it is not significant, from 3σ the part has changed.</source>
        <translation>در مقایسه با کالیبراسیون پیشین %L1 (%L2): هر تغییر برابر این کالیبراسیون منهای پیشین ± ۱σ تغییر است؛ زیر ۲σ معنادار نیست و از ۳σ به بالا قطعه تغییر کرده است.</translation>
    </message>
    <message>
        <source>The previous calibration was exported with --force: not a valid calibration.</source>
        <translation>کالیبراسیون پیشین با --force صادر شده بود: کالیبراسیون معتبری نیست.</translation>
    </message>
    <message>
        <source>%1 %2: %3 ± %4 %5 (%6σ): %7</source>
        <translation>%L1 %L2: %L3 ± %L4 %L5 (%L6σ): %L7</translation>
    </message>
    <message>
        <source>U (k = 2) at 1 g, worst: %1 mg before, %2 mg now.</source>
        <translation>U (k = ۲) در ۱ g، بدترین: پیش‌تر %L1 mg، اکنون %L2 mg.</translation>
    </message>
    <message>
        <source>%1 figures: %2 not significant, %3 possibly changed, %4 changed.</source>
        <translation>%L1 شاخص: %L2 بی‌معنا، %L3 شاید تغییرکرده، %L4 تغییرکرده.</translation>
    </message>
    <message>
        <source>Against the previous calibration of %1, made %2 (below 2σ a change is not significant, from 3σ the part has changed):</source>
        <translation>در برابر کالیبراسیون پیشین %L1، ساخته‌شده در %L2 (تغییر کمتر از ۲σ معنادار نیست و از ۳σ به بالا قطعه تغییر کرده است):</translation>
    </message>
</context>
<context>
    <name>ChartText</name>
    <message>
        <source>Residual per trial: no trial was used</source>
        <translation>باقی‌مانده برای هر آزمون: هیچ آزمونی به کار نرفت</translation>
    </message>
    <message>
        <source>Normalised residual per trial (%1σ flags a trial)</source>
        <translation>باقی‌ماندهٔ بهنجار هر آزمون (%L1σ آزمون را علامت می‌زند)</translation>
    </message>
    <message>
        <source>slide</source>
        <translation>لغزش</translation>
    </message>
    <message>
        <source>static</source>
        <translation>ایستا</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>علامت‌خورده</translation>
    </message>
    <message>
        <source>flag threshold</source>
        <translation>آستانهٔ علامت</translation>
    </message>
    <message>
        <source>√(χ²/rows)</source>
        <translation>√(χ²/سطرها)</translation>
    </message>
    <message>
        <source>Verification run, axis %1</source>
        <translation>اجرای راستی‌آزمایی، محور %L1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>زمان (s)</translation>
    </message>
    <message>
        <source>f%1 (m/s²)</source>
        <translation>f%L1 (m/s²)</translation>
    </message>
    <message>
        <source>trials %1 to %2, in the order of the trial table</source>
        <translation>آزمون‌های %L1 تا %L2، به ترتیب جدول آزمون‌ها</translation>
    </message>
</context>
<context>
    <name>DatasheetText</name>
    <message>
        <source>%1 ± %2</source>
        <translation>%L1 ± %L2</translation>
    </message>
    <message>
        <source>±%1 %2</source>
        <translation>±%L1 %L2</translation>
    </message>
    <message>
        <source>Figure (± 1σ)</source>
        <translation>کمیت (± ۱σ)</translation>
    </message>
    <message>
        <source>Datasheet limit</source>
        <translation>حد برگهٔ مشخصات</translation>
    </message>
    <message>
        <source>Datasheet figures: not available.</source>
        <translation>کمیت‌های برگهٔ مشخصات: در دسترس نیست.</translation>
    </message>
    <message>
        <source>%1 (outside)</source>
        <translation>%L1 (بیرون از حد)</translation>
    </message>
    <message>
        <source>Sensitivity (LSB/g)</source>
        <translation>حساسیت (LSB/g)</translation>
    </message>
    <message>
        <source>Zero-g offset (counts)</source>
        <translation>آفست در صفر g (شمارش)</translation>
    </message>
    <message>
        <source>Zero-g offset (mg)</source>
        <translation>آفست در صفر g (mg)</translation>
    </message>
    <message>
        <source>%1, %2, %3 mg</source>
        <translation>%L1، %L2، %L3 mg</translation>
    </message>
    <message>
        <source>%1 (%2 %)</source>
        <translation>%L1 (%L2 %)</translation>
    </message>
    <message>
        <source>Nonlinearity (µg/g²)</source>
        <translation>ناخطی‌بودن (µg/g²)</translation>
    </message>
    <message>
        <source>Non-orthogonality (90° minus the angle between two sensor axes): xy %1, yz %2, zx %3 mrad.</source>
        <translation>ناعمود بودن (۹۰° منهای زاویهٔ میان دو محور حسگر): xy %L1، yz %L2، zx %L3 mrad.</translation>
    </message>
    <message>
        <source>The session names no known part (sensor.part), so there are no datasheet limits to compare with.</source>
        <translation>جلسه قطعهٔ شناخته‌شده‌ای را نام نمی‌برد (sensor.part)، پس حدی از برگهٔ مشخصات برای مقایسه در دست نیست.</translation>
    </message>
    <message>
        <source>%1, axis %2</source>
        <translation>%L1، محور %L2</translation>
    </message>
    <message>
        <source>Every figure is inside the %1 datasheet&apos;s limits.</source>
        <translation>همهٔ کمیت‌ها درون حدهای برگهٔ مشخصات %L1 هستند.</translation>
    </message>
    <message>
        <source>OUTSIDE THE %1 DATASHEET: %2.</source>
        <translation>بیرون از برگهٔ مشخصات %L1: %L2.</translation>
    </message>
    <message>
        <source>A part far outside its datasheet usually means a wiring or range-setting mistake.</source>
        <translation>قطعه‌ای که بسیار بیرون از برگهٔ مشخصات خود باشد معمولاً نشانهٔ اشتباه در سیم‌کشی یا در تنظیم بازهٔ اندازه‌گیری است.</translation>
    </message>
    <message>
        <source>Datasheet figures per sensor axis, with the limits of the %1 datasheet. Cross-axis to j: what the axis reads per g along fixture axis j, as a misalignment angle and in % (definitions: docs/physics.md §6).</source>
        <translation>کمیت‌های برگهٔ مشخصات برای هر محور حسگر، با حدهای برگهٔ مشخصات %L1. حساسیت متقاطع به j: آنچه محور به ازای هر g در امتداد محور j نگهدارنده می‌خواند، به صورت زاویهٔ ناهم‌راستایی و به درصد (تعریف‌ها: docs/physics.md §۶).</translation>
    </message>
    <message>
        <source>Datasheet figures per sensor axis. Cross-axis to j: what the axis reads per g along fixture axis j, as a misalignment angle and in % (definitions: docs/physics.md §6).</source>
        <translation>کمیت‌های برگهٔ مشخصات برای هر محور حسگر. حساسیت متقاطع به j: آنچه محور به ازای هر g در امتداد محور j نگهدارنده می‌خواند، به صورت زاویهٔ ناهم‌راستایی و به درصد (تعریف‌ها: docs/physics.md §۶).</translation>
    </message>
    <message>
        <source>Deviation from nominal %1 (%)</source>
        <translation>انحراف از مقدار اسمی %L1 (%)</translation>
    </message>
    <message>
        <source>Cross-axis to %1: mrad (%)</source>
        <translation>حساسیت متقاطع به %L1: mrad (%)</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>stopped</source>
        <translation>متوقف</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>در حال اتصال</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>در حال دریافت داده</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>در حال اتصال دوباره</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>پایان یافت</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>ناموفق</translation>
    </message>
    <message>
        <source>cannot open %1: permission denied (or the port is in use). Add yourself to the serial-port group and log in again: sudo usermod -aG dialout $USER</source>
        <translation>%L1 باز نمی‌شود: اجازهٔ دسترسی نیست (یا درگاه در حال استفاده است). خود را به گروه درگاه سریال اضافه کنید و دوباره وارد شوید: sudo usermod -aG dialout $USER</translation>
    </message>
    <message>
        <source>cannot open %1: it is a folder, not a serial port</source>
        <translation>%L1 باز نمی‌شود: یک پوشه است، نه درگاه سریال</translation>
    </message>
    <message>
        <source>cannot open %1: it is a regular file, not a serial port (to read a recording, use it as a samples file)</source>
        <translation>%L1 باز نمی‌شود: یک فایل معمولی است، نه درگاه سریال (برای خواندن یک ضبط، آن را به‌عنوان فایل نمونه‌ها به کار ببرید)</translation>
    </message>
    <message>
        <source>cannot open %1: no such device (is it plugged in? typed paths such as /dev/pts/N or symlinks are accepted)</source>
        <translation>%L1 باز نمی‌شود: چنین دستگاهی نیست (آیا وصل است؟ مسیرهای تایپ‌شده مانند /dev/pts/N یا symlink پذیرفته می‌شوند)</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%L1 باز نمی‌شود: %L2</translation>
    </message>
</context>
<context>
    <name>ResultText</name>
    <message>
        <source>%1 ± %2</source>
        <translation>%L1 ± %L2</translation>
    </message>
    <message>
        <source>sensitivity deviation, axis %1</source>
        <translation>انحراف حساسیت، محور %L1</translation>
    </message>
    <message>
        <source>zero-g offset, axis %1</source>
        <translation>آفست در صفر g، محور %L1</translation>
    </message>
    <message>
        <source>cross-axis to %1, axis %2</source>
        <translation>حساسیت متقاطع به %L1، محور %L2</translation>
    </message>
    <message>
        <source>nonlinearity, axis %1</source>
        <translation>ناخطی‌بودن، محور %L1</translation>
    </message>
    <message>
        <source>; </source>
        <translation>؛ </translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%L1: %L2</translation>
    </message>
    <message>
        <source>conforms</source>
        <translation>منطبق</translation>
    </message>
    <message>
        <source>does not conform</source>
        <translation>نامنطبق</translation>
    </message>
    <message>
        <source>indeterminate</source>
        <translation>نامعین</translation>
    </message>
    <message>
        <source>Figure (value ± U)</source>
        <translation>کمیت (مقدار ± U)</translation>
    </message>
    <message>
        <source>Datasheet limit</source>
        <translation>حد برگهٔ مشخصات</translation>
    </message>
    <message>
        <source>Conformity</source>
        <translation>انطباق</translation>
    </message>
    <message>
        <source>The result cannot be stated: %1.</source>
        <translation>نتیجه را نمی‌توان اعلام کرد: %L1.</translation>
    </message>
    <message>
        <source>No statement of conformity: the result cannot be stated.</source>
        <translation>بیانیهٔ انطباقی در کار نیست: نتیجه را نمی‌توان اعلام کرد.</translation>
    </message>
    <message>
        <source>Not a valid calibration: no conformity statement.</source>
        <translation>کالیبراسیون معتبری نیست: بیانیهٔ انطباقی صادر نمی‌شود.</translation>
    </message>
    <message>
        <source>Limits: the %1 datasheet.</source>
        <translation>حدها: برگهٔ مشخصات %L1.</translation>
    </message>
    <message>
        <source>±%1 %2</source>
        <translation>±%L1 %L2</translation>
    </message>
    <message>
        <source>Sensitivity (LSB/g)</source>
        <translation>حساسیت (LSB/g)</translation>
    </message>
    <message>
        <source>Deviation from nominal %1 (%)</source>
        <translation>انحراف از مقدار اسمی %L1 (%)</translation>
    </message>
    <message>
        <source>mg</source>
        <translation>mg</translation>
    </message>
    <message>
        <source>±%1, ±%2, ±%3 mg</source>
        <translation>±%L1، ±%L2، ±%L3 mg</translation>
    </message>
    <message>
        <source>Zero-g offset (mg)</source>
        <translation>آفست در صفر g (mg)</translation>
    </message>
    <message>
        <source>Cross-axis to %1 (%)</source>
        <translation>حساسیت متقاطع به %L1 (%)</translation>
    </message>
    <message>
        <source>Nonlinearity (µg/g²)</source>
        <translation>ناخطی‌بودن (µg/g²)</translation>
    </message>
    <message>
        <source>Nonlinearity: not measured (a linear model was fitted).</source>
        <translation>ناخطی‌بودن: اندازه‌گیری نشده است (مدل خطی برازش شد).</translation>
    </message>
    <message>
        <source>the session names no known part (sensor.part), so there are no datasheet limits to compare with</source>
        <translation>نشست هیچ قطعهٔ شناخته‌شده‌ای را نام نمی‌برد (sensor.part)، پس حدی از برگهٔ مشخصات برای مقایسه در دست نیست</translation>
    </message>
    <message>
        <source>the coefficients file gives no uncertainties, and the decision rule needs them</source>
        <translation>فایل ضرایب عدم‌قطعیتی نمی‌دهد و قاعدهٔ تصمیم به آن نیاز دارد</translation>
    </message>
    <message>
        <source>no figure has a datasheet limit</source>
        <translation>هیچ کمیتی در برگهٔ مشخصات حد ندارد</translation>
    </message>
    <message>
        <source>No statement of conformity: %1.</source>
        <translation>بیانیهٔ انطباقی در کار نیست: %L1.</translation>
    </message>
    <message>
        <source>Conforms to the %1 datasheet: for all %2 figures with a datasheet limit, the value ± U lies inside the limit.</source>
        <translation>با برگهٔ مشخصات %L1 منطبق است: برای همهٔ %L2 کمیتی که در برگهٔ مشخصات حد دارند، مقدار ± U درون حد است.</translation>
    </message>
    <message>
        <source>Does not conform to the %1 datasheet: for %2 of %3 figures the value ∓ U lies outside the limit (%4).</source>
        <translation>با برگهٔ مشخصات %L1 منطبق نیست: برای %L2 از %L3 کمیت، مقدار ∓ U بیرون از حد است (%L4).</translation>
    </message>
    <message>
        <source>Indeterminate for %1 more (%2).</source>
        <translation>برای %L1 کمیت دیگر نامعین است (%L2).</translation>
    </message>
    <message>
        <source>Indeterminate against the %1 datasheet: no figure lies outside its limit, but for %2 of %3 figures the interval value ± U reaches over the limit (%4), so conformity can be neither stated nor denied.</source>
        <translation>انطباق با برگهٔ مشخصات %L1 نامعین است: هیچ کمیتی بیرون از حد خود نیست، اما برای %L2 از %L3 کمیت بازهٔ مقدار ± U از حد فراتر می‌رود (%L4)؛ پس انطباق را نه می‌توان اعلام کرد و نه رد.</translation>
    </message>
    <message>
        <source>Decision rule: a statement with a guard band equal to U (ILAC-G8:09/2019, 4.2.3; JCGM 106:2012). A figure conforms when its value ± U lies inside the datasheet limit; it does not conform when its value ∓ U lies outside the limit; otherwise it is indeterminate. The part&apos;s statement is the worst of its figures&apos;. U = k·u with k = %1; u is the figure&apos;s standard uncertainty, propagated from the calibration&apos;s parameter covariance.</source>
        <translation>قاعدهٔ تصمیم: بیانیه با باند محافظی برابر با U (ILAC-G8:09/2019، بند ۴.۲.۳؛ JCGM 106:2012). کمیتی منطبق است که مقدار ± U آن درون حد برگهٔ مشخصات باشد؛ منطبق نیست اگر مقدار ∓ U آن بیرون از حد باشد؛ در غیر این صورت نامعین است. بیانیهٔ قطعه بدترینِ بیانیه‌های کمیت‌های آن است. U = k·u با k = %L1؛ u عدم‌قطعیت استاندارد کمیت است که از کوواریانس پارامترهای کالیبراسیون منتشر شده است.</translation>
    </message>
    <message>
        <source>Per sensor axis: the value ± U, its expanded uncertainty (coverage factor k = %1, about 95 %). Cross-axis to j: the axis&apos;s reading per g along fixture axis j, in % of its sensitivity.</source>
        <translation>برای هر محور حسگر: مقدار ± U، یعنی عدم‌قطعیت بسط‌یافتهٔ آن (ضریب پوشش k = %L1، حدود ۹۵ %). حساسیت متقاطع به j: خوانش محور به ازای هر g در امتداد محور j نگهدارنده، بر حسب درصدی از حساسیت خودش.</translation>
    </message>
    <message>
        <source>Per sensor axis, without uncertainties: the coefficients file gives none. Cross-axis to j: the axis&apos;s reading per g along fixture axis j, in % of its sensitivity.</source>
        <translation>برای هر محور حسگر، بدون عدم‌قطعیت: فایل ضرایب عدم‌قطعیتی نمی‌دهد. حساسیت متقاطع به j: خوانش محور به ازای هر g در امتداد محور j نگهدارنده، بر حسب درصدی از حساسیت خودش.</translation>
    </message>
</context>
<context>
    <name>UncertaintyText</name>
    <message>
        <source>&lt;%1 %</source>
        <translation>&lt;%L1 %</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%L1 %</translation>
    </message>
    <message>
        <source>sensor noise</source>
        <translation>نوفهٔ حسگر</translation>
    </message>
    <message>
        <source>fixture placement</source>
        <translation>جای‌گذاری در نگهدارنده</translation>
    </message>
    <message>
        <source>caliper</source>
        <translation>کولیس</translation>
    </message>
    <message>
        <source>slide integration</source>
        <translation>انتگرال‌گیری لغزش</translation>
    </message>
    <message>
        <source>model error</source>
        <translation>خطای مدل</translation>
    </message>
    <message>
        <source>unexplained scatter (χ²/dof scaling)</source>
        <translation>پراکندگی توضیح‌داده‌نشده (مقیاس‌بندی χ²/dof)</translation>
    </message>
    <message>
        <source>parameters (not split by source)</source>
        <translation>پارامترها (بدون تفکیک بر پایهٔ منبع)</translation>
    </message>
    <message>
        <source>Temperature of the rests used: temperature not recorded (the samples have no temp_c column), so the range of temperature over which U holds is not known.</source>
        <translation>دمای حالت‌های سکونِ به‌کاررفته: دما ثبت نشده است (نمونه‌ها ستون temp_c ندارند)، پس بازهٔ دمایی که U در آن برقرار است معلوم نیست.</translation>
    </message>
    <message>
        <source>Temperature of the rests used: %1–%2 °C (mean %3 °C); U holds over this range.</source>
        <translation>دمای حالت‌های سکونِ به‌کاررفته: %L1–%L2 °C (میانگین %L3 °C)؛ U در این بازه برقرار است.</translation>
    </message>
    <message>
        <source>Quantity (mg; budget: % of u_c²)</source>
        <translation>کمیت (mg؛ بودجه: % از u_c²)</translation>
    </message>
    <message>
        <source>No expanded uncertainty can be stated: %1.</source>
        <translation>هیچ عدم‌قطعیت بسط‌یافته‌ای نمی‌توان اعلام کرد: %L1.</translation>
    </message>
    <message>
        <source>Expanded uncertainty of the calibrated output per fixture axis: U = %1·u_c (GUM, k = %1, about 95 % coverage), from the parameter covariance and the model error, worst and RMS over %2 orientations; mg = 10⁻³ g with g = %3 m/s². U covers the calibration, not the noise of the reading itself. Budget: each source&apos;s share of u_c² at 1 g.</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ خروجی کالیبره‌شده برای هر محور نگهدارنده: U = %L1·u_c (GUM، k = %L1، پوشش حدود ۹۵ %)، از کوواریانس پارامترها و خطای مدل، بدترین مقدار و RMS روی %L2 جهت‌گیری؛ mg = ۱۰⁻³ g با g = %L3 m/s². U کالیبراسیون را پوشش می‌دهد، نه نوفهٔ خودِ خوانش را. بودجه: سهم هر منبع از u_c² در ۱ g.</translation>
    </message>
    <message>
        <source>Not a valid calibration: %1. These figures are for information only.</source>
        <translation>کالیبراسیون معتبری نیست: %L1. این ارقام فقط برای آگاهی‌اند.</translation>
    </message>
    <message>
        <source>U (k = %1) at 1 g, worst</source>
        <translation>U (k = %L1) در ۱ g، بدترین</translation>
    </message>
    <message>
        <source>U (k = %1) at 1 g, RMS</source>
        <translation>U (k = %L1) در ۱ g، RMS</translation>
    </message>
    <message>
        <source>over the session&apos;s %1–%2 g</source>
        <translation>در بازهٔ %L1–%L2 g نشست</translation>
    </message>
    <message>
        <source>over the session&apos;s range (no trial data: 1 g only)</source>
        <translation>در بازهٔ نشست (بدون دادهٔ آزمون: فقط ۱ g)</translation>
    </message>
    <message>
        <source>U (k = %1) %2, worst</source>
        <translation>U (k = %L1) %L2، بدترین</translation>
    </message>
    <message>
        <source>U (k = %1) %2, RMS</source>
        <translation>U (k = %L1) %L2، RMS</translation>
    </message>
    <message>
        <source>Budget at 1 g: %1</source>
        <translation>بودجه در ۱ g: %L1</translation>
    </message>
    <message>
        <source>One raw sample&apos;s noise, 1σ (not in U)</source>
        <translation>نوفهٔ یک نمونهٔ خام، ۱σ (بیرون از U)</translation>
    </message>
    <message>
        <source>U (k = %1) of a single-sample reading, worst</source>
        <translation>U (k = %L1) خوانش تک‌نمونه‌ای، بدترین</translation>
    </message>
    <message>
        <source>A reading made from one raw sample also carries the sensor&apos;s noise, which U leaves out: how much of it remains depends on the rate and averaging of the readings, not on the calibration.</source>
        <translation>خوانشی که از یک نمونهٔ خام ساخته شود نوفهٔ حسگر را نیز با خود دارد که U آن را کنار می‌گذارد: اینکه چه اندازه از آن بماند به نرخ و میانگین‌گیری خوانش‌ها بستگی دارد، نه به کالیبراسیون.</translation>
    </message>
</context>
<context>
    <name>accelcal</name>
    <message>
        <source>Calibrate a three-axis accelerometer with a rail, a caliper and gravity.</source>
        <translation>کالیبره کردن شتاب‌سنج سه‌محوره با ریل، کولیس و گرانش.</translation>
    </message>
    <message>
        <source>Use this ini file for the settings.</source>
        <translation>از این فایل ini برای تنظیمات استفاده شود.</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::ReplaySource</name>
    <message>
        <source>replay of %1 at %2× real time</source>
        <translation>پخش دوبارهٔ %L1 با %L2× زمان واقعی</translation>
    </message>
    <message>
        <source>replay of %1 as fast as possible</source>
        <translation>پخش دوبارهٔ %L1 با بیشترین سرعت ممکن</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SerialSource</name>
    <message>
        <source>serial %1 at %2 baud</source>
        <translation>درگاه سریال %L1 با %L2 باود</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SerialWorker</name>
    <message>
        <source>cannot configure %1 (%2 baud): %3</source>
        <translation>%L1 پیکربندی نمی‌شود (%L2 باود): %L3</translation>
    </message>
    <message>
        <source>device clock in %1 (detected: %2 ticks per second of arrival time)</source>
        <translation>ساعت دستگاه بر حسب %L1 (تشخیص‌داده‌شده: %L2 تیک در هر ثانیه از زمان رسیدن)</translation>
    </message>
    <message>
        <source>device clock in %1 (the device&apos;s identification says so)</source>
        <translation>ساعت دستگاه بر حسب %L1 (شناسهٔ خود دستگاه چنین می‌گوید)</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>خطای ناشناخته</translation>
    </message>
    <message>
        <source>%1: %2; the port was closed, reopening every %3 s</source>
        <translation>%L1: %L2؛ درگاه بسته شد، هر %L3 ثانیه دوباره باز می‌شود</translation>
    </message>
    <message>
        <source>%1: reconnected</source>
        <translation>%L1: دوباره وصل شد</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SessionStore</name>
    <message>
        <source>%1: cannot create the session folder</source>
        <translation>%L1: پوشهٔ نشست ایجاد نمی‌شود</translation>
    </message>
    <message>
        <source>%1 already holds a session; choose an empty folder or resume it</source>
        <translation>%L1 از قبل یک نشست دارد؛ یک پوشهٔ خالی انتخاب کنید یا همان نشست را ادامه دهید</translation>
    </message>
    <message>
        <source>%1: cannot move the previous recording aside</source>
        <translation>%L1: ضبط قبلی را نمی‌توان کنار گذاشت</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SimSource</name>
    <message>
        <source>simulated sensor plugged in again</source>
        <translation>حسگر شبیه‌سازی‌شده دوباره وصل شد</translation>
    </message>
    <message>
        <source>simulated sensor unplugged: no data for %1 s</source>
        <translation>حسگر شبیه‌سازی‌شده جدا شد: %L1 ثانیه بدون داده</translation>
    </message>
    <message>
        <source>waiting for the simulated sensor</source>
        <translation>در انتظار حسگر شبیه‌سازی‌شده</translation>
    </message>
    <message>
        <source>simulated sensor at %1 Hz, %2× real time</source>
        <translation>حسگر شبیه‌سازی‌شده با %L1 هرتز، %L2× زمان واقعی</translation>
    </message>
    <message>
        <source>simulated sensor at %1 Hz</source>
        <translation>حسگر شبیه‌سازی‌شده با %L1 هرتز</translation>
    </message>
</context>
<context>
    <name>accelcal::acquire::SourceWorker</name>
    <message>
        <source>device: %1</source>
        <translation>دستگاه: %L1</translation>
    </message>
    <message>
        <source>the device says: %1</source>
        <translation>دستگاه می‌گوید: %L1</translation>
    </message>
    <message>
        <source>a line from the device could not be read: %1</source>
        <translation>یک سطر از دستگاه خوانده نشد: %L1</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::CalibrationWizard</name>
    <message>
        <source>AccelCal — calibrate a sensor</source>
        <translation>AccelCal — کالیبره‌کردن حسگر</translation>
    </message>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; &amp;قبلی</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>&amp;بعدی &gt;</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>انصراف</translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation>&amp;پایان</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::CertificatePreview</name>
    <message>
        <source>The certificate&apos;s first page is previewed here once there is a fit.</source>
        <translation>پیش‌نمایش صفحهٔ نخست گواهی، هنگامی که برازشی در دست باشد، اینجا نشان داده می‌شود.</translation>
    </message>
    <message>
        <source>Page 1 of the calibration certificate, as it will be written</source>
        <translation>صفحهٔ ۱ گواهی کالیبراسیون، همان‌گونه که نوشته خواهد شد</translation>
    </message>
    <message>
        <source>Preparing the certificate&apos;s first page…</source>
        <translation>در حال آماده‌سازی صفحهٔ نخست گواهی…</translation>
    </message>
    <message>
        <source>Page 1 of the certificate of %1 with %2, as it will be written.</source>
        <translation>صفحهٔ ۱ گواهیِ %L1 با %L2، همان‌گونه که نوشته خواهد شد.</translation>
    </message>
    <message>
        <source>No preview of the certificate: %1</source>
        <translation>پیش‌نمایشی از گواهی در دست نیست: %L1</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::CertificateRunner</name>
    <message>
        <source>Calibration certificate</source>
        <translation>گواهی کالیبراسیون</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ConnectionPanel</name>
    <message>
        <source>Simulated sensor</source>
        <translation>حسگر شبیه‌سازی‌شده</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>درگاه سریال</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>بازپخش یک ضبط</translation>
    </message>
    <message>
        <source>Where the samples come from</source>
        <translation>منبع نمونه‌ها</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;اتصال</translation>
    </message>
    <message>
        <source>Open the source and start streaming (or stop it)</source>
        <translation>باز کردن منبع و شروع جریان داده (یا توقف آن)</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>&amp;منبع</translation>
    </message>
    <message>
        <source>A listed port, or type any path (/dev/pts/N, a symlink)</source>
        <translation>یکی از درگاه‌های فهرست‌شده، یا هر مسیری را تایپ کنید (/dev/pts/N، یک symlink)</translation>
    </message>
    <message>
        <source>↻</source>
        <translation>↻</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>فهرست دوبارهٔ درگاه‌های سریال</translation>
    </message>
    <message>
        <source>detect</source>
        <translation>تشخیص خودکار</translation>
    </message>
    <message>
        <source>Unit of the device&apos;s timestamp column; detect: from how fast the timestamps advance as the samples arrive</source>
        <translation>یکای ستون زمان دستگاه؛ تشخیص خودکار: از سرعت پیشروی زمان‌ها هنگام رسیدن نمونه‌ها</translation>
    </message>
    <message>
        <source>Show all ports</source>
        <translation>نمایش همهٔ درگاه‌ها</translation>
    </message>
    <message>
        <source>Also list the legacy ttyS ports, which most PCs have whether or not a device is connected to them</source>
        <translation>درگاه‌های قدیمی ttyS را هم فهرست کن؛ بیشتر رایانه‌ها این درگاه‌ها را دارند، چه دستگاهی به آن‌ها وصل باشد چه نباشد</translation>
    </message>
    <message>
        <source>Bits per second; any positive rate may be typed</source>
        <translation>بیت بر ثانیه؛ هر نرخ مثبتی را می‌توان تایپ کرد</translation>
    </message>
    <message>
        <source>Text, columns detected</source>
        <translation>متنی، ستون‌ها خودکار تشخیص داده می‌شوند</translation>
    </message>
    <message>
        <source>Text, columns given</source>
        <translation>متنی، ستون‌ها مشخص‌شده</translation>
    </message>
    <message>
        <source>Binary frames (A5 5A, CRC-16)</source>
        <translation>قاب‌های دودویی (A5 5A، CRC-16)</translation>
    </message>
    <message>
        <source>How the device prints samples</source>
        <translation>نحوهٔ چاپ نمونه‌ها توسط دستگاه</translation>
    </message>
    <message>
        <source>Field indices of t, ex, ey, ez (t = -1: no timestamp)</source>
        <translation>شمارهٔ فیلدهای t، ex، ey، ez (t = -1: بدون برچسب زمانی)</translation>
    </message>
    <message>
        <source>seconds</source>
        <translation>ثانیه</translation>
    </message>
    <message>
        <source>milliseconds</source>
        <translation>میلی‌ثانیه</translation>
    </message>
    <message>
        <source>microseconds</source>
        <translation>میکروثانیه</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>تخمین</translation>
    </message>
    <message>
        <source>Nominal sample rate; needed only without device timestamps</source>
        <translation>نرخ نمونه‌برداری اسمی؛ فقط در نبود برچسب زمانی دستگاه لازم است</translation>
    </message>
    <message>
        <source>&amp;Port</source>
        <translation>&amp;درگاه</translation>
    </message>
    <message>
        <source>&amp;Baud</source>
        <translation>&amp;نرخ baud</translation>
    </message>
    <message>
        <source>&amp;Format</source>
        <translation>&amp;قالب</translation>
    </message>
    <message>
        <source>C&amp;olumns</source>
        <translation>&amp;ستون‌ها</translation>
    </message>
    <message>
        <source>&amp;Time unit</source>
        <translation>یکای &amp;زمان</translation>
    </message>
    <message>
        <source>&amp;Rate</source>
        <translation>&amp;نرخ</translation>
    </message>
    <message>
        <source>A samples CSV (t,ex,ey,ez) recorded earlier</source>
        <translation>یک فایل CSV نمونه‌ها (t,ex,ey,ez) که پیش‌تر ضبط شده</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the file</source>
        <translation>انتخاب فایل</translation>
    </message>
    <message>
        <source>Samples (*.csv *.txt)</source>
        <translation>نمونه‌ها (*.csv *.txt)</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>با بیشترین سرعت ممکن</translation>
    </message>
    <message>
        <source>Replay speed relative to real time</source>
        <translation>سرعت بازپخش نسبت به زمان واقعی</translation>
    </message>
    <message>
        <source>F&amp;ile</source>
        <translation>&amp;فایل</translation>
    </message>
    <message>
        <source>Sp&amp;eed</source>
        <translation>&amp;سرعت</translation>
    </message>
    <message>
        <source>Sample rate of the simulated sensor</source>
        <translation>نرخ نمونه‌برداری حسگر شبیه‌سازی‌شده</translation>
    </message>
    <message>
        <source>Simulated time per real second (1 = real time)</source>
        <translation>زمان شبیه‌سازی‌شده به ازای هر ثانیهٔ واقعی (۱ = زمان واقعی)</translation>
    </message>
    <message>
        <source>Which simulated sensor (its errors are drawn from this seed)</source>
        <translation>کدام حسگر شبیه‌سازی‌شده (خطاهای آن از این seed تولید می‌شوند)</translation>
    </message>
    <message>
        <source>R&amp;ate</source>
        <translation>&amp;نرخ</translation>
    </message>
    <message>
        <source>Spee&amp;d</source>
        <translation>&amp;سرعت</translation>
    </message>
    <message>
        <source>S&amp;eed</source>
        <translation>&amp;بذر (seed)</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;قطع اتصال</translation>
    </message>
    <message>
        <source>choose a serial port or type its path</source>
        <translation>یک درگاه سریال انتخاب کنید یا مسیر آن را تایپ کنید</translation>
    </message>
    <message>
        <source>the baud rate must be a positive whole number, not &apos;%1&apos;</source>
        <translation>نرخ baud باید یک عدد صحیح مثبت باشد، نه «%L1»</translation>
    </message>
    <message>
        <source>columns: give four field indices for t, ex, ey, ez, e.g. &apos;0 1 2 3&apos;</source>
        <translation>ستون‌ها: چهار شمارهٔ فیلد برای t، ex، ey، ez بدهید، مثلاً «0 1 2 3»</translation>
    </message>
    <message>
        <source>choose the recording to replay</source>
        <translation>ضبطی را که باید بازپخش شود انتخاب کنید</translation>
    </message>
    <message>
        <source>Which part is simulated: noise, offsets, sensitivity and cross-axis errors from its datasheet</source>
        <translation>کدام قطعه شبیه‌سازی می‌شود: نوفه، آفست‌ها، حساسیت و خطای محورهای متقاطع از برگه‌ی مشخصات آن</translation>
    </message>
    <message>
        <source>gentle: smooth slides of 0.8 to 3 s</source>
        <translation>آرام: لغزش‌های نرم ۰٫۸ تا ۳ ثانیه</translation>
    </message>
    <message>
        <source>brisk: fast pushes of 0.4 to 0.8 s</source>
        <translation>تند: هل‌دادن‌های سریع ۰٫۴ تا ۰٫۸ ثانیه</translation>
    </message>
    <message>
        <source>rough: vibration, a knock at the stop, tremor</source>
        <translation>خشن: لرزش، ضربه در انتهای ریل، رعشه‌ی دست</translation>
    </message>
    <message>
        <source>plan: exactly the planned slide</source>
        <translation>طبق برنامه: دقیقاً لغزش برنامه‌ریزی‌شده</translation>
    </message>
    <message>
        <source>How the simulated hand performs the slides</source>
        <translation>دست شبیه‌سازی‌شده لغزش‌ها را چگونه انجام می‌دهد</translation>
    </message>
    <message>
        <source>Se&amp;nsor</source>
        <translation>&amp;حسگر</translation>
    </message>
    <message>
        <source>&amp;Operator</source>
        <translation>ا&amp;پراتور</translation>
    </message>
    <message>
        <source>unknown simulated sensor or operator</source>
        <translation>حسگر یا اپراتور شبیه‌سازی‌شده‌ی ناشناخته</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ExportPage</name>
    <message>
        <source>Certificate, page &amp;1</source>
        <translation>گواهی، صفحهٔ &amp;۱</translation>
    </message>
    <message>
        <source>AccelCal &amp;coefficients and certificate</source>
        <translation>&amp;ضرایب و گواهی AccelCal</translation>
    </message>
    <message>
        <source>To an&amp;other tool</source>
        <translation>برای ابزاری &amp;دیگر</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>خروجی</translation>
    </message>
    <message>
        <source>Write the coefficients. The session folder already holds the manifest and the samples.</source>
        <translation>نوشتن ضرایب. پوشهٔ جلسه از قبل manifest و نمونه‌ها را در خود دارد.</translation>
    </message>
    <message>
        <source>Where to write the coefficients JSON (format v1)</source>
        <translation>محل نوشتن فایل JSON ضرایب (قالب v1)</translation>
    </message>
    <message>
        <source>&amp;Export coefficients</source>
        <translation>&amp;خروجی گرفتن از ضرایب</translation>
    </message>
    <message>
        <source>Write the file now (Finish does it too)</source>
        <translation>فایل را اکنون بنویس (دکمهٔ پایان هم این کار را می‌کند)</translation>
    </message>
    <message>
        <source>&amp;Coefficients file</source>
        <translation>فایل &amp;ضرایب</translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation>&amp;پایان</translation>
    </message>
    <message>
        <source>there is no determined fit to export</source>
        <translation>هیچ برازش تعیین‌شده‌ای برای خروجی وجود ندارد</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>خروجی گرفتن ناموفق بود: %L1</translation>
    </message>
    <message>
        <source>Calibration ce&amp;rtificate (PDF)…</source>
        <translation>&amp;گواهی کالیبراسیون (PDF)…</translation>
    </message>
    <message>
        <source>Export the coefficients if not done yet, then write the calibration certificate of this session (as accelcal report)</source>
        <translation>اگر ضرایب هنوز خروجی گرفته نشده‌اند، ابتدا خروجی بگیر و سپس گواهی کالیبراسیون این نشست را بنویس (همانند accelcal report)</translation>
    </message>
    <message>
        <source>Writing the certificate %1 …</source>
        <translation>در حال نوشتن گواهی %L1 …</translation>
    </message>
    <message>
        <source>Certificate written to %1.</source>
        <translation>گواهی در %L1 نوشته شد.</translation>
    </message>
    <message>
        <source>The certificate could not be written: %1</source>
        <translation>نوشتن گواهی ممکن نشد: %L1</translation>
    </message>
    <message>
        <source>The certificate is still being written; Finish when it is done.</source>
        <translation>گواهی هنوز در حال نوشته‌شدن است؛ پس از پایان آن، دکمهٔ پایان را بزنید.</translation>
    </message>
    <message>
        <source>Session: %1
To reproduce the fit from the files: %2</source>
        <translation>جلسه: %L1
برای بازتولید برازش از روی فایل‌ها: %L2</translation>
    </message>
    <message>
        <source>Written %1.
The session %2 is complete; %3 gives the same coefficients.</source>
        <translation>%L1 نوشته شد.
جلسهٔ %L2 کامل است؛ اجرای %L3 همین ضرایب را می‌دهد.</translation>
    </message>
    <message>
        <source>Export an&amp;yway (not a valid calibration)</source>
        <translation>&amp;با این حال صادر کن (کالیبراسیون معتبری نیست)</translation>
    </message>
    <message>
        <source>Write the coefficients although the fit is refused, as accelcal fit --force: the file and the certificate then say NOT A VALID CALIBRATION on their first line</source>
        <translation>ضرایب را با وجود رد شدن برازش بنویس، مانند accelcal fit --force: آن‌گاه پرونده و گواهی در سطر نخست خود می‌گویند NOT A VALID CALIBRATION (کالیبراسیون معتبری نیست)</translation>
    </message>
    <message>
        <source>refused: not a valid calibration: %1 Nothing was written to %2. Redo the trials named on the fit page, or tick “Export anyway (not a valid calibration)”.</source>
        <translation>رد شد: کالیبراسیون معتبری نیست: %L1 چیزی در %L2 نوشته نشد. آزمون‌های نام‌برده در صفحهٔ برازش را دوباره انجام دهید، یا «با این حال صادر کن (کالیبراسیون معتبری نیست)» را علامت بزنید.</translation>
    </message>
    <message>
        <source>NOT A VALID CALIBRATION: written with “Export anyway”; the file says so on its first line.
</source>
        <translation>کالیبراسیون معتبری نیست: با «با این حال صادر کن» نوشته شد؛ پرونده این را در سطر نخست خود می‌گوید.
</translation>
    </message>
    <message>
        <source>Not a valid calibration: nothing is written unless “Export anyway (not a valid calibration)” below is ticked.</source>
        <translation>کالیبراسیون معتبری نیست: چیزی نوشته نمی‌شود، مگر آن‌که «با این حال صادر کن (کالیبراسیون معتبری نیست)» در پایین علامت خورده باشد.</translation>
    </message>
    <message>
        <source>Redo first: %1.</source>
        <translation>نخست این‌ها را دوباره انجام دهید: %L1.</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>چرا: %L1</translation>
    </message>
    <message>
        <source>Export refused: not a valid calibration (why: above). Nothing was written to %1.</source>
        <translation>صدور رد شد: کالیبراسیون معتبری نیست (چرایی: بالا). چیزی در %L1 نوشته نشد.</translation>
    </message>
    <message>
        <source>Kept in the calibration history of %1 (calibrations kept: %2): %3</source>
        <translation>در تاریخچهٔ کالیبراسیون %L1 نگه داشته شد (کالیبراسیون‌های نگه‌داشته: %L2): %L3</translation>
    </message>
    <message>
        <source>Warning: not kept in the calibration history: %1</source>
        <translation>هشدار: در تاریخچهٔ کالیبراسیون نگه داشته نشد: %L1</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::FitPage</name>
    <message>
        <source>&amp;History</source>
        <translation>&amp;تاریخچه</translation>
    </message>
    <message>
        <source>No calibration to compare: the fit is not determined.</source>
        <translation>کالیبراسیونی برای مقایسه نیست: برازش تعیین نشده است.</translation>
    </message>
    <message>
        <source> mg</source>
        <translation> mg</translation>
    </message>
    <message>
        <source>none</source>
        <translation>هیچ</translation>
    </message>
    <message>
        <source>A precision target: the largest expanded uncertainty U (k = 2) at 1 g the calibration may have to be exported, in milli-g (accelcal fit --require-u). None: a consistent calibration is exported with its U, whatever it is</source>
        <translation>هدف دقت: بزرگ‌ترین عدم‌قطعیت بسط‌یافتهٔ U (k = ۲) در ۱ g که کالیبراسیون برای صادر شدن می‌تواند داشته باشد، بر حسب میلی‌g (accelcal fit --require-u). هیچ: کالیبراسیونِ سازگار با U خودش صادر می‌شود، هر چه باشد</translation>
    </message>
    <message>
        <source>&amp;Target U:</source>
        <translation>&amp;هدف U:</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>برازش</translation>
    </message>
    <message>
        <source>The calibration fitted to the recorded trials, with 1σ uncertainties.</source>
        <translation>کالیبراسیون برازش‌شده بر آزمون‌های ضبط‌شده، همراه با عدم‌قطعیت‌های ۱σ.</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>T row x</source>
        <translation>T سطر x</translation>
    </message>
    <message>
        <source>T row y</source>
        <translation>T سطر y</translation>
    </message>
    <message>
        <source>T row z</source>
        <translation>T سطر z</translation>
    </message>
    <message>
        <source>A row x</source>
        <translation>A سطر x</translation>
    </message>
    <message>
        <source>A row y</source>
        <translation>A سطر y</translation>
    </message>
    <message>
        <source>A row z</source>
        <translation>A سطر z</translation>
    </message>
    <message>
        <source>S row x</source>
        <translation>S سطر x</translation>
    </message>
    <message>
        <source>S row y</source>
        <translation>S سطر y</translation>
    </message>
    <message>
        <source>S row z</source>
        <translation>S سطر z</translation>
    </message>
    <message>
        <source>b</source>
        <translation>b</translation>
    </message>
    <message>
        <source>Coefficients in raw units (T: m/s² per unit, b: m/s²) ± 1σ</source>
        <translation>ضرایب بر حسب یکاهای خام (T: m/s² به ازای هر یکا، b: m/s²) ± ۱σ</translation>
    </message>
    <message>
        <source>Normalised residual per trial (flagged above 3)</source>
        <translation>باقی‌ماندهٔ نرمال‌شدهٔ هر آزمون (بالاتر از ۳ علامت‌گذاری می‌شود)</translation>
    </message>
    <message>
        <source>How well each trial agrees with the fit; flagged trials in red</source>
        <translation>میزان سازگاری هر آزمون با برازش؛ آزمون‌های علامت‌خورده به رنگ قرمز</translation>
    </message>
    <message>
        <source>Trials whose residual exceeds 3σ</source>
        <translation>آزمون‌هایی که باقی‌ماندهٔ آن‌ها از ۳σ بیشتر است</translation>
    </message>
    <message>
        <source>&amp;Redo flagged trial</source>
        <translation>&amp;تکرار آزمون علامت‌خورده</translation>
    </message>
    <message>
        <source>Go back and record the selected flagged trial again</source>
        <translation>بازگشت و ضبط دوبارهٔ آزمون علامت‌خوردهٔ انتخاب‌شده</translation>
    </message>
    <message>
        <source>Fitting %1 trials from %2 …</source>
        <translation>برازش %L1 آزمون از %L2 …</translation>
    </message>
    <message>
        <source>fitting…</source>
        <translation>در حال برازش…</translation>
    </message>
    <message>
        <source>done in %1 s</source>
        <translation>انجام شد در %L1 ثانیه</translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>جلسه خوانده نشد: %L1</translation>
    </message>
    <message>
        <source>
rejected %1: %2</source>
        <translation>
رد شد %L1: %L2</translation>
    </message>
    <message>
        <source>Model: %1, %2 trials used, condition %3; static rms %4 m/s², displacement rms %5 mm, χ²/dof %6.</source>
        <translation>مدل: %L1، %L2 آزمون استفاده شد، عدد وضعیت %L3؛ rms ایستا %L4 m/s²، rms جابه‌جایی %L5 میلی‌متر، χ²/dof %L6.</translation>
    </message>
    <message>
        <source>NOT DETERMINED: %1 Nothing can be exported yet.</source>
        <translation>تعیین‌نشده: %L1 هنوز چیزی برای خروجی وجود ندارد.</translation>
    </message>
    <message>
        <source>%1: residual %2σ — redo it or check the caliper reading</source>
        <translation>%L1: باقی‌مانده %L2σ — آن را تکرار کنید یا خوانش کولیس را بررسی کنید</translation>
    </message>
    <message>
        <source>No trial is flagged.</source>
        <translation>هیچ آزمونی علامت نخورده است.</translation>
    </message>
    <message>
        <source>Undetermined: %1 — %2; %3
</source>
        <translation>تعیین‌نشده: %L1 — %L2؛ %L3
</translation>
    </message>
    <message>
        <source>Add next (%1): %2
</source>
        <translation>افزودن بعدی (%L1): %L2
</translation>
    </message>
    <message>
        <source>Every parameter of the model is determined by the trials.</source>
        <translation>همهٔ پارامترهای مدل توسط آزمون‌ها تعیین شده‌اند.</translation>
    </message>
    <message>
        <source>trial</source>
        <translation>آزمون</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>علامت‌خورده</translation>
    </message>
    <message>
        <source>trial number</source>
        <translation>شمارهٔ آزمون</translation>
    </message>
    <message>
        <source>normalised residual</source>
        <translation>باقی‌ماندهٔ نرمال‌شده</translation>
    </message>
    <message>
        <source>&amp;Uncertain fixture (joint mode)</source>
        <translation>&amp;فیکسچر نامطمئن (حالت توأم)</translation>
    </message>
    <message>
        <source>Adds a gravity-norm row at every rest and the slides&apos; displacement magnitudes, which do not depend on how well the fixture is placed, and states the fixture&apos;s precision as a prior instead of estimating it; reports how much the result depends on it.</source>
        <translation>در هر سکون یک سطر نُرم گرانش و اندازهٔ جابه‌جایی لغزش‌ها را می‌افزاید که به دقت قرارگیری فیکسچر بستگی ندارند، و دقت فیکسچر را به‌جای برآورد، به‌صورت پیشین اعلام می‌کند؛ و گزارش می‌دهد نتیجه چقدر به آن وابسته است.</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>How well the fixture places the sensor: 1σ per axis, in degrees</source>
        <translation>دقت قرارگیری حسگر توسط فیکسچر: ۱σ برای هر محور، بر حسب درجه</translation>
    </message>
    <message>
        <source>Re&amp;fit</source>
        <translation>&amp;برازش دوباره</translation>
    </message>
    <message>
        <source>Fixture precision:</source>
        <translation>دقت فیکسچر:</translation>
    </message>
    <message>
        <source>Joint mode, fixture prior %1°: %2 norm rows, %3 orientation rows, %4 slide rows; gravity-norm rms %5 m/s².</source>
        <translation>حالت توأم، پیشین فیکسچر %L1°: %L2 سطر نُرم، %L3 سطر جهت‌گیری، %L4 سطر لغزش؛ rms نُرم گرانش %L5 m/s².</translation>
    </message>
    <message>
        <source>%1: disagrees with the other trials — redo it</source>
        <translation>%L1: با آزمون‌های دیگر ناسازگار است — دوباره انجامش دهید</translation>
    </message>
    <message>
        <source>NOT A VALID CALIBRATION: the export page will not write it unless you tick “Export anyway (not a valid calibration)”.</source>
        <translation>کالیبراسیون معتبری نیست: صفحهٔ صدور آن را نمی‌نویسد، مگر آن‌که «با این حال صادر کن (کالیبراسیون معتبری نیست)» را علامت بزنید.</translation>
    </message>
    <message>
        <source>Redo first: %1.</source>
        <translation>نخست این‌ها را دوباره انجام دهید: %L1.</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>چرا: %L1</translation>
    </message>
    <message>
        <source>The calibration in the units of the sensor&apos;s datasheet, per sensor axis, ± 1σ; red: outside the part&apos;s datasheet limit</source>
        <translation>کالیبراسیون به یکاهای برگهٔ مشخصات حسگر، برای هر محور حسگر، ± ۱σ؛ قرمز: بیرون از حد برگهٔ مشخصات قطعه</translation>
    </message>
    <message>
        <source>&amp;Datasheet units</source>
        <translation>یکاهای &amp;برگهٔ مشخصات</translation>
    </message>
    <message>
        <source>Ra&amp;w coefficients</source>
        <translation>ضرایب &amp;خام</translation>
    </message>
    <message>
        <source>No datasheet figures: the fit is not determined.</source>
        <translation>کمیت‌های برگهٔ مشخصات در دست نیست: برازش تعیین نشده است.</translation>
    </message>
    <message>
        <source>richest determined</source>
        <translation>غنی‌ترین مدل تعیین‌شده</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>خطی</translation>
    </message>
    <message>
        <source>quadratic</source>
        <translation>درجه دو</translation>
    </message>
    <message>
        <source>Which model to fit (accelcal fit --model)</source>
        <translation>کدام مدل برازش شود (accelcal fit --model)</translation>
    </message>
    <message>
        <source>R&amp;obust</source>
        <translation>مقا&amp;وم</translation>
    </message>
    <message>
        <source>Down-weight trials with large residuals (accelcal fit --robust)</source>
        <translation>کاهش وزن آزمون‌هایی با باقیماندهٔ بزرگ (accelcal fit --robust)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>The caliper&apos;s resolution, used as its 1σ (accelcal fit --caliper-resolution)</source>
        <translation>تفکیک‌پذیری کولیس، به‌عنوان ۱σ آن (accelcal fit --caliper-resolution)</translation>
    </message>
    <message>
        <source>none: each rest&apos;s own variance</source>
        <translation>هیچ: واریانس خود هر سکون</translation>
    </message>
    <message>
        <source>A noise model from accelcal noise --json (raw units): the rest means&apos; and integrals&apos; σ come from it (accelcal fit --noise)</source>
        <translation>مدل نویز از accelcal noise --json (واحد خام): σ میانگین‌های سکون و انتگرال‌ها از آن می‌آید (accelcal fit --noise)</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;مرور…</translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation>&amp;مدل:</translation>
    </message>
    <message>
        <source>&amp;Caliper 1σ:</source>
        <translation>۱σ &amp;کولیس:</translation>
    </message>
    <message>
        <source>&amp;Noise model:</source>
        <translation>مدل &amp;نویز:</translation>
    </message>
    <message>
        <source>Noise model</source>
        <translation>مدل نویز</translation>
    </message>
    <message>
        <source>Noise model (*.json);;All files (*)</source>
        <translation>مدل نویز (*.json);;همهٔ پرونده‌ها (*)</translation>
    </message>
    <message>
        <source>Not fitted: %1</source>
        <translation>برازش نشد: %L1</translation>
    </message>
    <message>
        <source>The expanded uncertainty (k = 2, GUM) of the calibrated output per fixture axis, in mg, from the parameter covariance and the model error; the budget: each source&apos;s share of u_c² at 1 g</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ (k = ۲، GUM) خروجی کالیبره‌شده برای هر محور فیکسچر، بر حسب mg، از کوواریانس پارامترها و خطای مدل؛ بودجه: سهم هر منبع از u_c² در ۱ g</translation>
    </message>
    <message>
        <source>&amp;Uncertainty (k = 2)</source>
        <translation>&amp;عدم‌قطعیت (k = ۲)</translation>
    </message>
    <message>
        <source>No expanded uncertainty: the fit is not determined.</source>
        <translation>بدون عدم‌قطعیت بسط‌یافته: برازش تعیین‌شده نیست.</translation>
    </message>
    <message>
        <source>%1: x %2 mg, y %3 mg, z %4 mg.</source>
        <translation>%L1: x %L2 mg، y %L3 mg، z %L4 mg.</translation>
    </message>
    <message>
        <source>Expanded uncertainty U (k = %5) at 1 g, worst: x %1 mg, y %2 mg, z %3 mg. %4</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ U (k = %L5) در ۱ g، بدترین مقدار: x %L1 mg، y %L2 mg، z %L3 mg. %L4</translation>
    </message>
    <message>
        <source>prior</source>
        <extracomment>joint mode's sensitivity table: the fixture prior of a refit (×0.25 … ×4)</extracomment>
        <translation>پیشین</translation>
    </message>
    <message>
        <source>°</source>
        <extracomment>joint mode's sensitivity table: that prior, degrees</extracomment>
        <translation>°</translation>
    </message>
    <message>
        <source>max |Δf| on 1 g (m/s²)</source>
        <extracomment>joint mode's sensitivity table: the largest change of the output on the 1 g sphere</extracomment>
        <translation>بیشینهٔ |Δf| روی ۱ g (m/s²)</translation>
    </message>
    <message>
        <source>max |Δθ|/σ</source>
        <extracomment>joint mode's sensitivity table: the largest change of a parameter, in its σ</extracomment>
        <translation>بیشینهٔ |Δθ|/σ</translation>
    </message>
    <message>
        <source>parameter</source>
        <extracomment>joint mode's sensitivity table: the parameter that changed most</extracomment>
        <translation>پارامتر</translation>
    </message>
    <message>
        <source>no orientation rows</source>
        <extracomment>the refit of the sensitivity table without a prior</extracomment>
        <translation>بدون سطرهای جهت‌گیری</translation>
    </message>
    <message>
        <source>not determined: %1</source>
        <extracomment>a refit of the sensitivity table; %1: why it is not determined</extracomment>
        <translation>تعیین نشد: %L1</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::LiveChart</name>
    <message>
        <source>Live sensor output; the newest sample is at the right edge</source>
        <translation>خروجی زندهٔ حسگر؛ جدیدترین نمونه در لبهٔ راست است</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Length of the time window shown</source>
        <translation>طول پنجرهٔ زمانی نمایش‌داده‌شده</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;مکث</translation>
    </message>
    <message>
        <source>Freeze the view; acquisition and recording go on</source>
        <translation>ثابت کردن نما؛ دریافت و ضبط داده ادامه می‌یابد</translation>
    </message>
    <message>
        <source>Fixed &amp;Y</source>
        <translation>Y &amp;ثابت</translation>
    </message>
    <message>
        <source>Use a fixed Y range instead of autoscaling</source>
        <translation>استفاده از بازهٔ ثابت Y به جای مقیاس‌بندی خودکار</translation>
    </message>
    <message>
        <source>Lower end of the fixed Y range</source>
        <translation>حد پایین بازهٔ ثابت Y</translation>
    </message>
    <message>
        <source>Upper end of the fixed Y range</source>
        <translation>حد بالای بازهٔ ثابت Y</translation>
    </message>
    <message>
        <source>Raw output</source>
        <translation>خروجی خام</translation>
    </message>
    <message>
        <source>Calibrated, m/s²</source>
        <translation>کالیبره‌شده، m/s²</translation>
    </message>
    <message>
        <source>Calibrated, g</source>
        <translation>کالیبره‌شده، g</translation>
    </message>
    <message>
        <source>Raw sensor output, or calibrated specific force when coefficients are loaded</source>
        <translation>خروجی خام حسگر، یا نیروی ویژهٔ کالیبره‌شده وقتی ضرایب بارگذاری شده‌اند</translation>
    </message>
    <message>
        <source>Save &amp;PNG…</source>
        <translation>ذخیرهٔ &amp;PNG…</translation>
    </message>
    <message>
        <source>Save the current view as a PNG image</source>
        <translation>ذخیرهٔ نمای فعلی به صورت تصویر PNG</translation>
    </message>
    <message>
        <source>Rest detected from the data (windowed variance against the rest noise)</source>
        <translation>سکون تشخیص‌داده‌شده از داده‌ها (واریانس پنجره‌ای در برابر نویز حالت سکون)</translation>
    </message>
    <message>
        <source>&amp;Window</source>
        <translation>&amp;پنجره</translation>
    </message>
    <message>
        <source>axis</source>
        <translation>محور</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>میانگین</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>min</source>
        <translation>کمینه</translation>
    </message>
    <message>
        <source>max</source>
        <translation>بیشینه</translation>
    </message>
    <message>
        <source>Statistics of the visible window</source>
        <translation>آمار پنجرهٔ قابل مشاهده</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;ادامه</translation>
    </message>
    <message>
        <source>raw output</source>
        <translation>خروجی خام</translation>
    </message>
    <message>
        <source>specific force (m/s²)</source>
        <translation>نیروی ویژه (m/s²)</translation>
    </message>
    <message>
        <source>specific force (g)</source>
        <translation>نیروی ویژه (g)</translation>
    </message>
    <message>
        <source>no data</source>
        <translation>بدون داده</translation>
    </message>
    <message>
        <source>still for %1 s</source>
        <translation>ساکن به مدت %L1 ثانیه</translation>
    </message>
    <message>
        <source>settling…</source>
        <translation>در حال نشست…</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>در حال حرکت</translation>
    </message>
    <message>
        <source>Save the view as PNG</source>
        <translation>ذخیرهٔ نما به صورت PNG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>تصاویر PNG (*.png)</translation>
    </message>
    <message>
        <source>s before the newest sample</source>
        <translation>ثانیه پیش از تازه‌ترین نمونه</translation>
    </message>
    <message>
        <source>The x axis counts back from the newest sample</source>
        <translation>محور x از تازه‌ترین نمونه به عقب می‌شمارد</translation>
    </message>
    <message>
        <source>newest sample at device time %1 s</source>
        <translation>تازه‌ترین نمونه در زمان دستگاه %L1 ثانیه</translation>
    </message>
    <message>
        <source>The sensor&apos;s temperature as it reports it, and whether the loaded calibration holds there</source>
        <translation>دمای حسگر، آن‌گونه که خودش گزارش می‌دهد، و اینکه کالیبراسیون بارشده در آن دما برقرار است یا نه</translation>
    </message>
    <message>
        <source>sensor at %1 °C</source>
        <translation>حسگر در %L1 °C</translation>
    </message>
    <message>
        <source>temperature not reported</source>
        <translation>دما گزارش نشده است</translation>
    </message>
    <message>
        <source>— outside %1–%2 °C, where the calibration holds</source>
        <translation>— بیرون از %L1–%L2 °C، بازه‌ای که کالیبراسیون در آن برقرار است</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::MainWindow</name>
    <message>
        <source>F&amp;irmware</source>
        <translation>&amp;فرم‌ور</translation>
    </message>
    <message>
        <source>Only %1 of %2 samples kept (%3): check the baud rate, the format and the columns</source>
        <translation>تنها %L1 از %L2 نمونه نگه داشته شد (%L3): نرخ باود، قالب و ستون‌ها را بررسی کنید</translation>
    </message>
    <message>
        <source>Only %1 of %2 samples kept: %3 lines rejected as time jumps; check the Time unit</source>
        <translation>تنها %L1 از %L2 نمونه نگه داشته شد: %L3 خط به‌عنوان پرش زمانی رد شد؛ یکای زمان را بررسی کنید</translation>
    </message>
    <message>
        <source>Only %1 of %2 samples kept: %3 lines rejected as time jumps; the timestamps look like %4 (set Time unit to %4, or to detect)</source>
        <translation>تنها %L1 از %L2 نمونه نگه داشته شد: %L3 خط به‌عنوان پرش زمانی رد شد؛ زمان‌ها به %L4 می‌مانند (یکای زمان را %L4 یا تشخیص خودکار بگذارید)</translation>
    </message>
    <message>
        <source>microseconds</source>
        <translation>میکروثانیه</translation>
    </message>
    <message>
        <source>milliseconds</source>
        <translation>میلی‌ثانیه</translation>
    </message>
    <message>
        <source>seconds</source>
        <translation>ثانیه</translation>
    </message>
    <message>
        <source>AccelCal</source>
        <translation>AccelCal</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>اتصال</translation>
    </message>
    <message>
        <source>&amp;Live monitor</source>
        <translation>&amp;پایش زنده</translation>
    </message>
    <message>
        <source>&amp;Table verification</source>
        <translation>&amp;راستی‌آزمایی با میز</translation>
    </message>
    <message>
        <source>&amp;Static calibration</source>
        <translation>کالیبراسیون &amp;ایستا</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>اصلی</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;کالیبره‌کردن…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Start the slide-trial wizard (Ctrl+K)</source>
        <translation>شروع راهنمای گام‌به‌گام آزمون‌های لغزشی (Ctrl+K)</translation>
    </message>
    <message>
        <source>&amp;Load coefficients…</source>
        <translation>&amp;بارگذاری ضرایب…</translation>
    </message>
    <message>
        <source>Load coefficients</source>
        <translation>بارگذاری ضرایب</translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation>ضرایب (*.json)</translation>
    </message>
    <message>
        <source>Show calibrated output in the live monitor</source>
        <translation>نمایش خروجی کالیبره‌شده در پایش زنده</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;فایل</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;خروج</translation>
    </message>
    <message>
        <source>Samples per second over the last second</source>
        <translation>نمونه بر ثانیه در یک ثانیهٔ اخیر</translation>
    </message>
    <message>
        <source>Bytes per second against what the baud rate can carry</source>
        <translation>بایت بر ثانیه در برابر ظرفیت نرخ baud</translation>
    </message>
    <message>
        <source>Lines or frames skipped by the parser</source>
        <translation>خط‌ها یا قاب‌هایی که تجزیه‌گر نادیده گرفته است</translation>
    </message>
    <message>
        <source>Gaps in the device time (lost samples, reconnects)</source>
        <translation>شکاف‌ها در زمان دستگاه (نمونه‌های ازدست‌رفته، اتصال‌های دوباره)</translation>
    </message>
    <message>
        <source>Where the samples are being recorded</source>
        <translation>محل ضبط نمونه‌ها</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%L1: %L2</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>متصل نیست</translation>
    </message>
    <message>
        <source>%1 samples/s</source>
        <translation>%L1 نمونه/s</translation>
    </message>
    <message>
        <source>%1 of %2 B/s%3</source>
        <translation>%L1 از %L2 B/s%L3</translation>
    </message>
    <message>
        <source> — near the baud limit!</source>
        <translation> — نزدیک به حد نرخ baud!</translation>
    </message>
    <message>
        <source>%1 B/s</source>
        <translation>%L1 B/s</translation>
    </message>
    <message>
        <source>%1 bad lines</source>
        <translation>%L1 خط نامعتبر</translation>
    </message>
    <message>
        <source>%1 gaps</source>
        <translation>%L1 شکاف</translation>
    </message>
    <message>
        <source>recording %1 (%2 samples)</source>
        <translation>در حال ضبط %L1 (%L2 نمونه)</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>ضبط نمی‌شود</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>اتصال ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>%1 — reconnecting automatically…</source>
        <translation>%L1 — در حال اتصال دوبارهٔ خودکار…</translation>
    </message>
    <message>
        <source>Reconnected at %1; recording goes on.</source>
        <translation>اتصال دوباره در %L1؛ ضبط ادامه دارد.</translation>
    </message>
    <message>
        <source>The source failed: connect again from the connection panel.</source>
        <translation>منبع از کار افتاد: از پنل اتصال دوباره وصل شوید.</translation>
    </message>
    <message>
        <source>Resume the unfinished session?</source>
        <translation>جلسهٔ ناتمام ادامه یابد؟</translation>
    </message>
    <message>
        <source>The session in %1 was not finished (the application was closed or crashed). Resume it? Every completed trial is kept.</source>
        <translation>جلسهٔ موجود در %L1 تمام نشده بود (برنامه بسته شد یا از کار افتاد). آن را ادامه می‌دهید؟ همهٔ آزمون‌های کامل‌شده حفظ می‌شوند.</translation>
    </message>
    <message>
        <source>Cannot resume %1: %2</source>
        <translation>ادامهٔ %L1 ممکن نیست: %L2</translation>
    </message>
    <message>
        <source>Calibration ce&amp;rtificate (PDF)…</source>
        <translation>&amp;گواهی کالیبراسیون (PDF)…</translation>
    </message>
    <message>
        <source>Write the calibration certificate of the session in view (as accelcal report)</source>
        <translation>نوشتن گواهی کالیبراسیون نشستی که در حال نمایش است (همانند accelcal report)</translation>
    </message>
    <message>
        <source>Nothing to certify on this page yet: open a session and its slide calibration (coefficients) first.</source>
        <translation>هنوز چیزی در این صفحه برای صدور گواهی نیست: ابتدا یک نشست و کالیبراسیون لغزشی آن (ضرایب) را باز کنید.</translation>
    </message>
    <message>
        <source>Nothing is fitted yet: finish the trials and the fit in the calibration wizard; its Export page writes the certificate.</source>
        <translation>هنوز برازشی انجام نشده است: آزمون‌ها و برازش را در راهنمای کالیبراسیون به پایان برسانید؛ صفحهٔ خروجی آن گواهی را می‌نویسد.</translation>
    </message>
    <message>
        <source>Nothing is fitted yet: calibrate a sensor first (Calibrate…), or open a session and its coefficients on the Table verification page.</source>
        <translation>هنوز برازشی انجام نشده است: ابتدا یک حسگر را کالیبره کنید (کالیبره‌کردن…)، یا یک نشست و ضرایب آن را در صفحهٔ راستی‌آزمایی با میز باز کنید.</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>گواهی کالیبراسیون</translation>
    </message>
    <message>
        <source>Writing the certificate %1 …</source>
        <translation>در حال نوشتن گواهی %L1 …</translation>
    </message>
    <message>
        <source>Certificate written to %1.</source>
        <translation>گواهی در %L1 نوشته شد.</translation>
    </message>
    <message>
        <source>The certificate could not be written: %1</source>
        <translation>نوشتن گواهی ممکن نشد: %L1</translation>
    </message>
    <message>
        <source>T&amp;hermal</source>
        <translation>&amp;دمایی</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::PlacementView</name>
    <message>
        <source>face %1 up, axis %2 along the rail</source>
        <translation>وجه %L1 رو به بالا، محور %L2 در امتداد ریل</translation>
    </message>
    <message>
        <source>tilted: face %1 up (%2° off), axis %3 along the rail (%4° off)</source>
        <translation>کج: وجه %L1 رو به بالا (%L2° انحراف)، محور %L3 در امتداد ریل (%L4° انحراف)</translation>
    </message>
    <message>
        <source>How to mount the fixture: the highlighted face points up, the rail runs left to right (the caliper distance is measured to the right)</source>
        <translation>نحوهٔ نصب فیکسچر: وجه برجسته‌شده رو به بالاست، ریل از چپ به راست امتداد دارد (فاصلهٔ کولیس به سمت راست اندازه‌گیری می‌شود)</translation>
    </message>
    <message>
        <source>rail +x</source>
        <translation>ریل +x</translation>
    </message>
    <message>
        <source>slide along the rail</source>
        <translation>لغزش در امتداد ریل</translation>
    </message>
    <message>
        <source>hold still (no slide)</source>
        <translation>ثابت نگه دارید (بدون لغزش)</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::PlanPage</name>
    <message>
        <source>Plan</source>
        <translation>برنامه</translation>
    </message>
    <message>
        <source>The trials AccelCal recommends, in order. Select one to see how the fixture is mounted.</source>
        <translation>آزمون‌هایی که AccelCal به ترتیب پیشنهاد می‌کند. یکی را انتخاب کنید تا نحوهٔ نصب فیکسچر را ببینید.</translation>
    </message>
    <message>
        <source>Planned trials; ✔ marks the ones recorded</source>
        <translation>آزمون‌های برنامه‌ریزی‌شده؛ ✔ آزمون‌های ضبط‌شده را نشان می‌دهد</translation>
    </message>
    <message>
        <source>%v of %m trials recorded</source>
        <translation>%v از %m آزمون ضبط شده</translation>
    </message>
    <message>
        <source>Placements that would add the most information now</source>
        <translation>جای‌گذاری‌هایی که اکنون بیشترین اطلاعات را می‌افزایند</translation>
    </message>
    <message>
        <source>Next best placements (appears once trials are recorded):</source>
        <translation>بهترین جای‌گذاری‌های بعدی (پس از ضبط آزمون‌ها نمایش داده می‌شود):</translation>
    </message>
    <message>
        <source>Next best placements (computing…):</source>
        <translation>بهترین جای‌گذاری‌های بعدی (در حال محاسبه…):</translation>
    </message>
    <message>
        <source>Next best placements: %1</source>
        <translation>بهترین جای‌گذاری‌های بعدی: %L1</translation>
    </message>
    <message>
        <source>Next best placements: the trials so far determine the model; continue with the plan.</source>
        <translation>بهترین جای‌گذاری‌های بعدی: آزمون‌های تاکنون مدل را تعیین می‌کنند؛ طبق برنامه ادامه دهید.</translation>
    </message>
    <message>
        <source>Next best placements:</source>
        <translation>بهترین جای‌گذاری‌های بعدی:</translation>
    </message>
    <message>
        <source>%1. %2 (gain %3)</source>
        <translation>%L1. %L2 (بهره %L3)</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::SessionPage</name>
    <message>
        <source>Target-driven: each next trial chosen, stops at the target accuracy</source>
        <translation>هدف‌محور: هر آزمون بعدی انتخاب می‌شود و با رسیدن به دقت هدف پایان می‌یابد</translation>
    </message>
    <message>
        <source> mg</source>
        <translation> mg</translation>
    </message>
    <message>
        <source>The accuracy the session should reach: the expanded uncertainty U (k = 2) of the calibrated output at 1 g, in its worst orientation. The session stops when it is reached, or says that this fixture cannot reach it.</source>
        <translation>دقتی که جلسه باید به آن برسد: عدم‌قطعیت گسترش‌یافتهٔ U (k = ۲) خروجی کالیبره‌شده در ۱ g، در بدترین جهت. جلسه با رسیدن به آن متوقف می‌شود، یا می‌گوید که این فیکسچر به آن نمی‌رسد.</translation>
    </message>
    <message>
        <source>%1 % of the %2&apos;s ±%3 mg zero-g tolerance</source>
        <translation>%L1 % از رواداری ±%L3 mg صفر-g قطعهٔ %L2</translation>
    </message>
    <message>
        <source>no datasheet tolerance to compare with (part not given)</source>
        <translation>رواداری دیتاشیتی برای مقایسه نیست (قطعه داده نشده)</translation>
    </message>
    <message>
        <source>Target &amp;accuracy</source>
        <translation>&amp;دقت هدف</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>جلسه</translation>
    </message>
    <message>
        <source>Which sensor, where, and where to keep the recording.</source>
        <translation>کدام حسگر، کجا، و محل نگهداری ضبط.</translation>
    </message>
    <message>
        <source>e.g. MPU6050-0042</source>
        <translation>مثلاً MPU6050-0042</translation>
    </message>
    <message>
        <source>An identifier for the sensor; it goes into every file</source>
        <translation>شناسه‌ای برای حسگر؛ در همهٔ فایل‌ها درج می‌شود</translation>
    </message>
    <message>
        <source>Units of the raw output the device prints</source>
        <translation>یکاهای خروجی خامی که دستگاه چاپ می‌کند</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>نامعلوم</translation>
    </message>
    <message>
        <source>Nominal raw units per g (from the data sheet); seeds the fit and the plausibility check of caliper readings</source>
        <translation>یکای خام اسمی به ازای هر g (از برگهٔ مشخصات)؛ مقدار اولیهٔ برازش و بررسی معقول بودن خوانش‌های کولیس</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>Local gravity; or compute it from latitude and altitude</source>
        <translation>گرانش محلی؛ یا آن را از عرض جغرافیایی و ارتفاع محاسبه کنید</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Geodetic latitude of the lab</source>
        <translation>عرض جغرافیایی ژئودتیک آزمایشگاه</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Height of the lab above sea level</source>
        <translation>ارتفاع آزمایشگاه از سطح دریا</translation>
    </message>
    <message>
        <source>&amp;Compute g</source>
        <translation>&amp;محاسبهٔ g</translation>
    </message>
    <message>
        <source>Set gravity from latitude and altitude (international gravity formula with free-air correction)</source>
        <translation>تنظیم گرانش از روی عرض جغرافیایی و ارتفاع (فرمول بین‌المللی گرانش با تصحیح هوای آزاد)</translation>
    </message>
    <message>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <source>Temperature of the sensor during the session</source>
        <translation>دمای حسگر در طول جلسه</translation>
    </message>
    <message>
        <source>Recommended (84 trials: faces, wedge slides, wedge holds)</source>
        <translation>پیشنهادی (۸۴ آزمون: وجه‌ها، لغزش‌های گُوه‌ای، نگه‌داشتن‌های گُوه‌ای)</translation>
    </message>
    <message>
        <source>Dynamic (recommended with brisk pushes: full quadratic model)</source>
        <translation>دینامیکی (پیشنهادی با هل‌دادن‌های تند: مدل درجه‌دوم کامل)</translation>
    </message>
    <message>
        <source>Six faces held still (classic, linear model only)</source>
        <translation>شش وجه در حالت سکون (کلاسیک، فقط مدل خطی)</translation>
    </message>
    <message>
        <source>One rail direction (6 slides: a quick check, not a calibration)</source>
        <translation>یک جهت ریل (۶ لغزش: یک بررسی سریع، نه کالیبراسیون)</translation>
    </message>
    <message>
        <source>Which trials to perform</source>
        <translation>کدام آزمون‌ها انجام شوند</translation>
    </message>
    <message>
        <source>The session is written here as it runs (samples and manifest)</source>
        <translation>جلسه در حین اجرا اینجا نوشته می‌شود (نمونه‌ها و manifest)</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the folder</source>
        <translation>انتخاب پوشه</translation>
    </message>
    <message>
        <source>Session folder</source>
        <translation>پوشهٔ جلسه</translation>
    </message>
    <message>
        <source>Sensor &amp;id</source>
        <translation>&amp;شناسهٔ حسگر</translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation>&amp;یکاها</translation>
    </message>
    <message>
        <source>&amp;Nominal scale (per g)</source>
        <translation>مقیاس &amp;اسمی (به ازای g)</translation>
    </message>
    <message>
        <source>&amp;Gravity</source>
        <translation>&amp;گرانش</translation>
    </message>
    <message>
        <source>&amp;Latitude, altitude</source>
        <translation>&amp;عرض جغرافیایی، ارتفاع</translation>
    </message>
    <message>
        <source>&amp;Temperature</source>
        <translation>&amp;دما</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;طرح</translation>
    </message>
    <message>
        <source>&amp;Folder</source>
        <translation>&amp;پوشه</translation>
    </message>
    <message>
        <source>Connect a sensor first (the connection panel of the main window).</source>
        <translation>ابتدا یک حسگر وصل کنید (پنل اتصال در پنجرهٔ اصلی).</translation>
    </message>
    <message>
        <source>Unknown plan &apos;%1&apos;.</source>
        <translation>طرح ناشناخته «%L1».</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>داده نشده</translation>
    </message>
    <message>
        <source>The part, if it is one AccelCal knows: the fit and the certificate compare the results with its datasheet limits. Choosing one sets its nominal scale.</source>
        <translation>قطعه، اگر AccelCal آن را بشناسد: برازش و گواهی نتایج را با حدهای برگهٔ مشخصات آن مقایسه می‌کنند. انتخاب آن، مقیاس اسمی‌اش را تنظیم می‌کند.</translation>
    </message>
    <message>
        <source>Pa&amp;rt</source>
        <translation>&amp;قطعه</translation>
    </message>
    <message>
        <source>From the device: %1. The units, the nominal scale and the part are its own.</source>
        <translation>از دستگاه: %L1. یکاها، مقیاس اسمی و قطعه را خود دستگاه گفته است.</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>اختیاری</translation>
    </message>
    <message>
        <source>The laboratory that calibrates: named on the certificate</source>
        <translation>آزمایشگاهی که کالیبره می‌کند: نامش بر گواهی می‌آید</translation>
    </message>
    <message>
        <source>Who performs the calibration: printed on the certificate&apos;s “Performed by” line</source>
        <translation>کسی که کالیبراسیون را انجام می‌دهد: نامش در سطر «انجام‌دهنده»ٔ گواهی چاپ می‌شود</translation>
    </message>
    <message>
        <source>Laborator&amp;y</source>
        <translation>&amp;آزمایشگاه</translation>
    </message>
    <message>
        <source>&amp;Operator</source>
        <translation>&amp;انجام‌دهنده</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::StaticIntervalModel</name>
    <message>
        <source>%1 (rest)</source>
        <translation>%L1 (سکون)</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Begin (s)</source>
        <translation>شروع (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>پایان (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>مدت (s)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>نمونه‌ها</translation>
    </message>
    <message>
        <source>Mean x</source>
        <translation>میانگین x</translation>
    </message>
    <message>
        <source>Mean y</source>
        <translation>میانگین y</translation>
    </message>
    <message>
        <source>Mean z</source>
        <translation>میانگین z</translation>
    </message>
    <message>
        <source>Residual (m/s²)</source>
        <translation>باقیمانده (m/s²)</translation>
    </message>
    <message>
        <source>Temperature (°C)</source>
        <translation>دما (°C)</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::StaticPage</name>
    <message>
        <source>Recording and static intervals</source>
        <translation>ضبط و بازه‌های ایستا</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>انحراف آلن</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>پارامتر</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>مقدار</translation>
    </message>
    <message>
        <source>1σ</source>
        <translation>۱σ</translation>
    </message>
    <message>
        <source>Open a recording with an initial rest and many static poses.</source>
        <translation>یک ضبط با سکون اولیه و وضعیت‌های ایستای متعدد باز کنید.</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>ضبط</translation>
    </message>
    <message>
        <source>&amp;Open recording…</source>
        <translation>&amp;باز کردن ضبط…</translation>
    </message>
    <message>
        <source>No recording loaded.</source>
        <translation>هیچ ضبطی بارگذاری نشده است.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>&amp;Detect intervals</source>
        <translation>&amp;تشخیص بازه‌ها</translation>
    </message>
    <message>
        <source>&amp;Initial rest:</source>
        <translation>&amp;سکون اولیه:</translation>
    </message>
    <message>
        <source>&amp;Window:</source>
        <translation>&amp;پنجره:</translation>
    </message>
    <message>
        <source>Threshold × &amp;q99:</source>
        <translation>ضریب آستانه × &amp;q99:</translation>
    </message>
    <message>
        <source>Shortest &amp;pose:</source>
        <translation>کوتاه‌ترین &amp;وضعیت:</translation>
    </message>
    <message>
        <source>Selected interval</source>
        <translation>بازهٔ انتخاب‌شده</translation>
    </message>
    <message>
        <source>&amp;Move edges</source>
        <translation>&amp;جابه‌جایی لبه‌ها</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;افزودن</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>&amp;حذف</translation>
    </message>
    <message>
        <source>&amp;Begin:</source>
        <translation>&amp;شروع:</translation>
    </message>
    <message>
        <source>&amp;End:</source>
        <translation>&amp;پایان:</translation>
    </message>
    <message>
        <source>Gravity-norm fit</source>
        <translation>برازش نُرم گرانش</translation>
    </message>
    <message>
        <source>Bias (4)</source>
        <translation>بایاس (۴)</translation>
    </message>
    <message>
        <source>Scale and bias (6)</source>
        <translation>مقیاس و بایاس (۶)</translation>
    </message>
    <message>
        <source>Linear (9)</source>
        <translation>خطی (۹)</translation>
    </message>
    <message>
        <source>Quadratic (not determined)</source>
        <translation>درجه دوم (تعیین‌نشده)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>هیچ</translation>
    </message>
    <message>
        <source>Huber</source>
        <translation>هوبر (Huber)</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>کوشی (Cauchy)</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;برازش</translation>
    </message>
    <message>
        <source>E&amp;xport coefficients…</source>
        <translation>&amp;صدور ضرایب…</translation>
    </message>
    <message>
        <source>Allan deviation of the se&amp;lected span</source>
        <translation>انحراف آلن بازهٔ &amp;انتخاب‌شده</translation>
    </message>
    <message>
        <source>&amp;Model:</source>
        <translation>&amp;مدل:</translation>
    </message>
    <message>
        <source>Robust &amp;loss:</source>
        <translation>&amp;تابع زیان مقاوم:</translation>
    </message>
    <message>
        <source>&amp;Gravity:</source>
        <translation>&amp;گرانش:</translation>
    </message>
    <message>
        <source>Cannot read the recording: %1</source>
        <translation>خواندن ضبط ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>%1 holds only %2 samples: too short for static detection.</source>
        <translation>%L1 فقط %L2 نمونه دارد: برای تشخیص ایستا بسیار کوتاه است.</translation>
    </message>
    <message>
        <source>%1: %2 samples, %3 s to %4 s.</source>
        <translation>%L1: %L2 نمونه، از %L3 ثانیه تا %L4 ثانیه.</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>یادداشت‌ها: %L1</translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation>ابتدا یک ضبط باز کنید.</translation>
    </message>
    <message>
        <source>Cannot detect static intervals: %1</source>
        <translation>تشخیص بازه‌های ایستا ممکن نیست: %L1</translation>
    </message>
    <message numerus="yes">
        <source>%n static interval(s) detected.</source>
        <translation>
            <numerusform>%Ln بازهٔ ایستا تشخیص داده شد.</numerusform>
        </translation>
    </message>
    <message>
        <source>The interval&apos;s begin (%1 s) must be before its end (%2 s).</source>
        <translation>شروع بازه (%L1 ثانیه) باید پیش از پایان آن (%L2 ثانیه) باشد.</translation>
    </message>
    <message>
        <source>%1 s to %2 s holds fewer than 2 samples.</source>
        <translation>بازهٔ %L1 ثانیه تا %L2 ثانیه کمتر از ۲ نمونه دارد.</translation>
    </message>
    <message>
        <source>%1 s to %2 s overlaps interval %3 (%4 s to %5 s).</source>
        <translation>بازهٔ %L1 ثانیه تا %L2 ثانیه با بازهٔ %L3 (%L4 ثانیه تا %L5 ثانیه) هم‌پوشانی دارد.</translation>
    </message>
    <message>
        <source>Select an interval to move its edges.</source>
        <translation>برای جابه‌جایی لبه‌های یک بازه، آن را انتخاب کنید.</translation>
    </message>
    <message>
        <source>Interval %1 now spans %2 s to %3 s (%4 samples).</source>
        <translation>بازهٔ %L1 اکنون از %L2 ثانیه تا %L3 ثانیه است (%L4 نمونه).</translation>
    </message>
    <message>
        <source>Interval %1 added (%2 samples).</source>
        <translation>بازهٔ %L1 افزوده شد (%L2 نمونه).</translation>
    </message>
    <message>
        <source>Select an interval to remove.</source>
        <translation>بازه‌ای را برای حذف انتخاب کنید.</translation>
    </message>
    <message>
        <source>Interval %1 removed.</source>
        <translation>بازهٔ %L1 حذف شد.</translation>
    </message>
    <message>
        <source>The intervals changed: fit again.</source>
        <translation>بازه‌ها تغییر کردند: دوباره برازش کنید.</translation>
    </message>
    <message>
        <source>Gravity norms cannot determine the quadratic model: use the linear model, or add known-orientation and slide trials (accelcal fit).</source>
        <translation>نُرم‌های گرانش نمی‌توانند مدل درجه دوم را تعیین کنند: از مدل خطی استفاده کنید، یا آزمون‌های با جهت‌گیری معلوم و آزمون‌های لغزش اضافه کنید (accelcal fit).</translation>
    </message>
    <message>
        <source>%1 poses, %2 distinct orientations (%3 needed): enough for this model.</source>
        <translation>%L1 وضعیت، %L2 جهت‌گیری متمایز (%L3 مورد لازم): برای این مدل کافی است.</translation>
    </message>
    <message>
        <source>Not enough poses (%1 distinct orientations of %2 needed): %3</source>
        <translation>وضعیت‌ها کافی نیستند (%L1 جهت‌گیری متمایز از %L2 مورد لازم): %L3</translation>
    </message>
    <message>
        <source>Not determined.</source>
        <translation>تعیین‌نشده.</translation>
    </message>
    <message>
        <source>The fit was refused: %1</source>
        <translation>برازش رد شد: %L1</translation>
    </message>
    <message>
        <source>%1 model: residual RMS %2 m/s² over %3 poses (uncalibrated spread %4 m/s²), condition %5, %6 iterations.</source>
        <translation>مدل %L1: RMS باقیمانده %L2 m/s² روی %L3 وضعیت (پراکندگی بدون کالیبراسیون %L4 m/s²)، عدد شرطی %L5، %L6 تکرار.</translation>
    </message>
    <message>
        <source>Fitted.</source>
        <translation>برازش شد.</translation>
    </message>
    <message>
        <source>There is no fit to export: fit first.</source>
        <translation>برازشی برای صدور وجود ندارد: ابتدا برازش کنید.</translation>
    </message>
    <message>
        <source>Cannot write the coefficients: %1</source>
        <translation>نوشتن ضرایب ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>Coefficients written to %1.</source>
        <translation>ضرایب در %L1 نوشته شد.</translation>
    </message>
    <message>
        <source>Select a static interval for the Allan deviation.</source>
        <translation>یک بازهٔ ایستا برای انحراف آلن انتخاب کنید.</translation>
    </message>
    <message>
        <source>Interval %1 holds %2 samples; the Allan deviation needs at least 8.</source>
        <translation>بازهٔ %L1 دارای %L2 نمونه است؛ انحراف آلن دست‌کم به ۸ نمونه نیاز دارد.</translation>
    </message>
    <message>
        <source>Cannot compute the Allan deviation: %1</source>
        <translation>محاسبهٔ انحراف آلن ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>raw units</source>
        <translation>واحدهای خام</translation>
    </message>
    <message>
        <source>Interval %1 (%2 s): white-noise density %3, %4, %5 raw/√Hz; bias instability %6, %7, %8 raw.</source>
        <translation>بازهٔ %L1 (%L2 ثانیه): چگالی نویز سفید %L3، %L4، %L5 raw/√Hz؛ ناپایداری بایاس %L6، %L7، %L8 raw.</translation>
    </message>
    <message>
        <source>Allan deviation of interval %1 computed.</source>
        <translation>انحراف آلن بازهٔ %L1 محاسبه شد.</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>باز کردن ضبط</translation>
    </message>
    <message>
        <source>Recordings (*.csv *.txt);;All files (*)</source>
        <translation>ضبط‌ها (*.csv *.txt);;همهٔ فایل‌ها (*)</translation>
    </message>
    <message>
        <source>Export coefficients</source>
        <translation>صدور ضرایب</translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation>ضرایب (*.json)</translation>
    </message>
    <message>
        <source>It cannot be cross-validated yet: %1</source>
        <translation>هنوز نمی‌توان آن را اعتبارسنجی متقابل کرد: %L1</translation>
    </message>
    <message>
        <source>Export an&amp;yway (not a valid calibration)</source>
        <translation>&amp;با این حال صادر کن (کالیبراسیون معتبری نیست)</translation>
    </message>
    <message>
        <source>Write the coefficients although the fit is refused; the file then says NOT A VALID CALIBRATION on its first line</source>
        <translation>ضرایب را با وجود رد شدن برازش بنویس؛ آن‌گاه پرونده در سطر نخست خود می‌گوید NOT A VALID CALIBRATION (کالیبراسیون معتبری نیست)</translation>
    </message>
    <message>
        <source>Not a valid calibration: %1. Export is refused; redo those poses, or tick “Export anyway” to write it marked as not valid.</source>
        <translation>کالیبراسیون معتبری نیست: %L1. صدور رد شد؛ آن وضعیت‌ها را دوباره بگیرید، یا «با این حال صادر کن» را علامت بزنید تا با نشان «نامعتبر» نوشته شود.</translation>
    </message>
    <message>
        <source>Refused: not a valid calibration: %1. Nothing was written to %2.</source>
        <translation>رد شد: کالیبراسیون معتبری نیست: %L1. چیزی در %L2 نوشته نشد.</translation>
    </message>
    <message>
        <source>Written to %1, marked NOT A VALID CALIBRATION.</source>
        <translation>در %L1 نوشته شد، با نشان NOT A VALID CALIBRATION (کالیبراسیون معتبری نیست).</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::TablePage</name>
    <message>
        <source>Auto: both, the better on held-out pairs</source>
        <translation>خودکار: هر دو، و بهتر روی جفت‌های کنارگذاشته</translation>
    </message>
    <message>
        <source>Plain: raw output to specific force</source>
        <translation>ساده: از خروجی خام به نیروی ویژه</translation>
    </message>
    <message>
        <source>Residual: corrects the slide calibration</source>
        <translation>باقی‌مانده: کالیبراسیون لغزشی را اصلاح می‌کند</translation>
    </message>
    <message>
        <source>Residual: the network learns what the slide calibration leaves, and its output is added to the calibration's. Auto trains both when a slide calibration is loaded and keeps the one that beats it on the validation pairs; without one, the plain network.</source>
        <translation>باقی‌مانده: شبکه آنچه را کالیبراسیون لغزشی باقی می‌گذارد می‌آموزد و خروجی آن به خروجی کالیبراسیون افزوده می‌شود. خودکار، هنگامی که کالیبراسیون لغزشی بارگذاری شده باشد، هر دو را آموزش می‌دهد و آن را نگه می‌دارد که روی جفت‌های اعتبارسنجی از آن بهتر است؛ بدون آن، شبکهٔ ساده را.</translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation>&amp;نوع:</translation>
    </message>
    <message>
        <source>A residual network corrects the slide calibration: open the slide coefficients first.</source>
        <translation>شبکهٔ باقی‌مانده کالیبراسیون لغزشی را اصلاح می‌کند: ابتدا ضرایب لغزشی را باز کنید.</translation>
    </message>
    <message>
        <source>Training the residual MLP…</source>
        <translation>در حال آموزش MLP باقی‌مانده…</translation>
    </message>
    <message>
        <source>Training the plain MLP…</source>
        <translation>در حال آموزش MLP ساده…</translation>
    </message>
    <message>
        <source>Trained the residual MLP: %1 after %2 epochs (best %3), %4 s.</source>
        <translation>MLP باقی‌مانده آموزش دید: %L1 پس از %L2 دوره (بهترین %L3)، %L4 ثانیه.</translation>
    </message>
    <message>
        <source>Trained the plain MLP: %1 after %2 epochs (best %3), %4 s.</source>
        <translation>MLP ساده آموزش دید: %L1 پس از %L2 دوره (بهترین %L3)، %L4 ثانیه.</translation>
    </message>
    <message>
        <source>On %1 held-out pairs the residual MLP beats the slide calibration on every axis (MSE %2 against %3 (m/s²)²).</source>
        <translation>روی %L1 جفت کنارگذاشته، MLP باقی‌مانده در همهٔ محورها از کالیبراسیون لغزشی بهتر است (MSE %L2 در برابر %L3 (m/s²)²).</translation>
    </message>
    <message>
        <source>On %1 held-out pairs the plain MLP beats the slide calibration on every axis (MSE %2 against %3 (m/s²)²).</source>
        <translation>روی %L1 جفت کنارگذاشته، MLP ساده در همهٔ محورها از کالیبراسیون لغزشی بهتر است (MSE %L2 در برابر %L3 (m/s²)²).</translation>
    </message>
    <message>
        <source>Expanded uncertainty (k = %1) of the MLP's output: %2 m/s² on x, y, z, from %3 held-out table pairs with their noise removed (physics.md eq. 3.4).</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ خروجی MLP (k = %L1): %L2 m/s² روی x، y، z، از %L3 جفت کنارگذاشتهٔ میز پس از کنار گذاشتن نوفهٔ آن‌ها (physics.md معادلهٔ ۳٫۴).</translation>
    </message>
    <message>
        <source>Expanded uncertainty (k = %1) of the MLP's output: %2 m/s² on x, y, z, from %3 held-out table pairs with their noise in it (no noise estimate): an upper bound.</source>
        <translation>عدم‌قطعیت بسط‌یافتهٔ خروجی MLP (k = %L1): %L2 m/s² روی x، y، z، از %L3 جفت کنارگذاشتهٔ میز که نوفهٔ آن‌ها در آن مانده است (بدون برآورد نوفه): یک کران بالا.</translation>
    </message>
    <message>
        <source>The MLP states no uncertainty: its file is from before AccelCal stated one.</source>
        <translation>MLP عدم‌قطعیتی اعلام نمی‌کند: پروندهٔ آن از پیش از آن است که AccelCal عدم‌قطعیت را اعلام کند.</translation>
    </message>
    <message>
        <source>The slide calibration states %1 m/s² (worst at 1 g).</source>
        <translation>کالیبراسیون لغزشی %L1 m/s² اعلام می‌کند (بدترین در ۱ g).</translation>
    </message>
    <message>
        <source>The network is residual: it corrects the 30-parameter calibration it was trained on, which its file holds.</source>
        <translation>شبکه باقی‌مانده است: کالیبراسیون ۳۰ پارامتری‌ای را که روی آن آموزش دیده اصلاح می‌کند، و پرونده‌اش آن را در خود دارد.</translation>
    </message>
    <message>
        <source>The network is residual: it corrects the 30-parameter calibration %1, which its file holds.</source>
        <translation>شبکه باقی‌مانده است: کالیبراسیون ۳۰ پارامتری %L1 را اصلاح می‌کند، و پرونده‌اش آن را در خود دارد.</translation>
    </message>
    <message>
        <source>Open a session with table experiments (simulate one with &quot;accelcal simulate --table&quot;).</source>
        <translation>یک نشست با آزمایش‌های میز باز کنید (با «accelcal simulate --table» یکی شبیه‌سازی کنید).</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>داده‌ها</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>باز کردن &amp;نشست…</translation>
    </message>
    <message>
        <source>Slide &amp;coefficients…</source>
        <translation>&amp;ضرایب لغزش…</translation>
    </message>
    <message>
        <source>Open &amp;network…</source>
        <translation>باز کردن &amp;شبکه…</translation>
    </message>
    <message>
        <source>No session loaded.</source>
        <translation>هیچ نشستی بارگذاری نشده است.</translation>
    </message>
    <message>
        <source>MLP training</source>
        <translation>آموزش MLP</translation>
    </message>
    <message>
        <source>Units per hidden layer, comma-separated (tansig layers).</source>
        <translation>تعداد واحد در هر لایهٔ پنهان، جداشده با ویرگول (لایه‌های tansig).</translation>
    </message>
    <message>
        <source>Levenberg–Marquardt</source>
        <translation>لونبرگ–مارکوارت (LM)</translation>
    </message>
    <message>
        <source>GD with momentum</source>
        <translation>گرادیان کاهشی با تکانه</translation>
    </message>
    <message>
        <source>At most this many training pairs: the table samples whose reference falls in one 0.5 m/s² cell are averaged into one pair, and every k-th pair is used if there are more.</source>
        <translation>حداکثر همین تعداد جفت آموزشی: نمونه‌های میز که مرجعشان در یک خانهٔ ۰٫۵ m/s² می‌افتد در یک جفت میانگین گرفته می‌شوند و اگر بیشتر باشند از هر k جفت یکی به کار می‌رود.</translation>
    </message>
    <message>
        <source>Weight decay ρ: training minimises (1 − ρ)·MSE + ρ·mean squared weight, which keeps the network smooth between the table experiments. 0: plain MSE.</source>
        <translation>کاهش وزن ρ: آموزش مقدار (۱ − ρ)·MSE + ρ·میانگین مربع وزن‌ها را کمینه می‌کند تا شبکه بین آزمایش‌های میز هموار بماند. ۰: همان MSE ساده.</translation>
    </message>
    <message>
        <source>&amp;Hidden layers:</source>
        <translation>&amp;لایه‌های پنهان:</translation>
    </message>
    <message>
        <source>&amp;Trainer:</source>
        <translation>&amp;آموزش‌دهنده:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>&amp;بذر:</translation>
    </message>
    <message>
        <source>E&amp;pochs:</source>
        <translation>&amp;دوره‌ها:</translation>
    </message>
    <message>
        <source>&amp;Max samples:</source>
        <translation>&amp;حداکثر نمونه‌ها:</translation>
    </message>
    <message>
        <source>&amp;Regularization ρ:</source>
        <translation>&amp;منظم‌سازی ρ:</translation>
    </message>
    <message>
        <source>&amp;Train</source>
        <translation>&amp;آموزش</translation>
    </message>
    <message>
        <source>Ca&amp;ncel</source>
        <translation>&amp;لغو</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>صدور</translation>
    </message>
    <message>
        <source>Export network (JSON)…</source>
        <translation>صدور شبکه (JSON)…</translation>
    </message>
    <message>
        <source>Export table (CSV)…</source>
        <translation>صدور جدول (CSV)…</translation>
    </message>
    <message>
        <source>Cancel the training before opening another session.</source>
        <translation>پیش از باز کردن نشست دیگر، آموزش را لغو کنید.</translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation>باز کردن نشست ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>The session has no usable table data: %1</source>
        <translation>نشست دادهٔ میز قابل‌استفاده ندارد: %L1</translation>
    </message>
    <message>
        <source>%1: %2 table samples, verification run of %3 samples.</source>
        <translation>%L1: %L2 نمونهٔ میز، اجرای راستی‌آزمایی با %L3 نمونه.</translation>
    </message>
    <message>
        <source>Session loaded.</source>
        <translation>نشست بارگذاری شد.</translation>
    </message>
    <message>
        <source>Session loaded, with problems: %1</source>
        <translation>نشست با مشکلاتی بارگذاری شد: %L1</translation>
    </message>
    <message>
        <source>Cannot read the coefficients: %1</source>
        <translation>خواندن ضرایب ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>Slide calibration %1 loaded.</source>
        <translation>کالیبراسیون لغزش %L1 بارگذاری شد.</translation>
    </message>
    <message>
        <source>Cancel the training before opening a network.</source>
        <translation>پیش از باز کردن یک شبکه، آموزش را لغو کنید.</translation>
    </message>
    <message>
        <source>Cannot read the network: %1</source>
        <translation>خواندن شبکه ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>Network %1 loaded.</source>
        <translation>شبکهٔ %L1 بارگذاری شد.</translation>
    </message>
    <message>
        <source>Unknown trainer.</source>
        <translation>آموزش‌دهندهٔ ناشناخته.</translation>
    </message>
    <message>
        <source>Hidden layers &quot;%1&quot;: give 1 to 8 comma-separated unit counts from 1 to 1000, e.g. 50,50.</source>
        <translation>لایه‌های پنهان «%L1»: ۱ تا ۸ عدد تعداد واحد از ۱ تا ۱۰۰۰، جداشده با ویرگول، وارد کنید؛ مثلاً 50,50.</translation>
    </message>
    <message>
        <source>Open a session with table experiments first.</source>
        <translation>ابتدا یک نشست با آزمایش‌های میز باز کنید.</translation>
    </message>
    <message>
        <source>Only %1 table samples: at least 10 are needed.</source>
        <translation>فقط %L1 نمونهٔ میز: دست‌کم ۱۰ نمونه لازم است.</translation>
    </message>
    <message>
        <source>Training %1 weights on %2 table pairs…</source>
        <translation>در حال آموزش %L1 وزن روی %L2 جفت میز…</translation>
    </message>
    <message>
        <source>Cancelling after the current epoch…</source>
        <translation>لغو پس از دورهٔ جاری…</translation>
    </message>
    <message>
        <source>Training cancelled after %1 epochs (%2 s); the network keeps the best weights so far, from epoch %3.</source>
        <translation>آموزش پس از %L1 دوره (%L2 ثانیه) لغو شد؛ شبکه بهترین وزن‌های تاکنون را از دورهٔ %L3 نگه می‌دارد.</translation>
    </message>
    <message>
        <source>There is no network to export: train one first.</source>
        <translation>شبکه‌ای برای صدور وجود ندارد: ابتدا یکی آموزش دهید.</translation>
    </message>
    <message>
        <source>Cannot write the network: %1</source>
        <translation>نوشتن شبکه ممکن نیست: %L1</translation>
    </message>
    <message>
        <source>Network written to %1.</source>
        <translation>شبکه در %L1 نوشته شد.</translation>
    </message>
    <message>
        <source>There is nothing to export: load a session with a verification run and a calibration or network.</source>
        <translation>چیزی برای صدور وجود ندارد: نشستی با اجرای راستی‌آزمایی و یک کالیبراسیون یا شبکه بارگذاری کنید.</translation>
    </message>
    <message>
        <source>Table written to %1.</source>
        <translation>جدول در %L1 نوشته شد.</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>باز کردن نشست</translation>
    </message>
    <message>
        <source>Session manifest (*.json)</source>
        <translation>مانیفست نشست (*.json)</translation>
    </message>
    <message>
        <source>Open slide calibration</source>
        <translation>باز کردن کالیبراسیون لغزش</translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation>ضرایب (*.json)</translation>
    </message>
    <message>
        <source>Open network</source>
        <translation>باز کردن شبکه</translation>
    </message>
    <message>
        <source>MLP model (*.json)</source>
        <translation>مدل MLP (*.json)</translation>
    </message>
    <message>
        <source>Export network</source>
        <translation>صدور شبکه</translation>
    </message>
    <message>
        <source>Export table</source>
        <translation>صدور جدول</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>فایل CSV (*.csv)</translation>
    </message>
    <message>
        <source>trained on the table verification page, not saved</source>
        <translation>آموزش‌دیده در صفحهٔ راستی‌آزمایی با میز، ذخیره‌نشده</translation>
    </message>
    <message>
        <source>Cannot write the table: %1</source>
        <translation>جدول نوشته نمی‌شود: %L1</translation>
    </message>
    <message>
        <source>On %1 held-out pairs the MLP does not beat the slide calibration on every axis (MSE %2 against %3 (m/s²)²): use the slide calibration.</source>
        <translation>روی %L1 جفت کنارگذاشته، MLP در همهٔ محورها از کالیبراسیون لغزشی بهتر نیست (MSE %L2 در برابر %L3 (m/s²)²): از کالیبراسیون لغزشی استفاده کنید.</translation>
    </message>
    <message>
        <source>epoch limit reached</source>
        <translation>سقف دوره‌ها رسید</translation>
    </message>
    <message>
        <source>validation stop</source>
        <translation>توقف با داده‌های اعتبارسنجی</translation>
    </message>
    <message>
        <source>performance goal met</source>
        <translation>هدف کارایی برآورده شد</translation>
    </message>
    <message>
        <source>minimum gradient reached</source>
        <translation>گرادیان به کمینه رسید</translation>
    </message>
    <message>
        <source>mu reached its maximum</source>
        <translation>μ به بیشینهٔ خود رسید</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>لغو شد</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <extracomment>the x, y and z values of one quantity, each already written as a number</extracomment>
        <translation>%L1، %L2، %L3</translation>
    </message>
    <message>
        <source>Estimating the MLP's uncertainty between the experiments: training %1 of %2 without a block of the table pairs…</source>
        <translation>برآورد عدم‌قطعیت MLP میان آزمایش‌ها: آموزش %L1 از %L2 بدون یک بلوک از جفت‌های میز…</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::ThermalPage</name>
    <message>
        <source>the calibration to compensate (coefficients JSON)</source>
        <translation>کالیبراسیونی که باید جبران شود (JSON ضرایب)</translation>
    </message>
    <message>
        <source>the sensor lying still while it warms or cools (samples CSV with temp_c)</source>
        <translation>حسگرِ بی‌حرکت در حالی که گرم یا سرد می‌شود (CSV نمونه‌ها با temp_c)</translation>
    </message>
    <message>
        <source>Open &amp;calibration…</source>
        <translation>باز کردن &amp;کالیبراسیون…</translation>
    </message>
    <message>
        <source>Open s&amp;oak…</source>
        <translation>باز کردن &amp;ضبط دمایی…</translation>
    </message>
    <message>
        <source>chosen by cross-validation</source>
        <translation>انتخاب‌شده با اعتبارسنجی متقابل</translation>
    </message>
    <message>
        <source>Polynomial order in (T − T_ref); each order needs 5 °C of swing</source>
        <translation>مرتبهٔ چندجمله‌ای بر حسب (T − T_ref)؛ هر مرتبه ۵ °C تغییر دما لازم دارد</translation>
    </message>
    <message>
        <source>also the sensitivity drift (needs each axis up and down)</source>
        <translation>رانش حساسیت نیز (هر محور باید رو به بالا و رو به پایین باشد)</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;برازش</translation>
    </message>
    <message>
        <source>&amp;Save coefficients…</source>
        <translation>&amp;ذخیرهٔ ضرایب…</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>کالیبراسیون</translation>
    </message>
    <message>
        <source>Soak</source>
        <translation>ضبط دمایی</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>مرتبه</translation>
    </message>
    <message>
        <source>Coefficients (*.json)</source>
        <translation>ضرایب (*.json)</translation>
    </message>
    <message>
        <source>Soak recording</source>
        <translation>ضبط دمایی</translation>
    </message>
    <message>
        <source>Samples (*.csv *.txt)</source>
        <translation>نمونه‌ها (*.csv *.txt)</translation>
    </message>
    <message>
        <source>Save coefficients</source>
        <translation>ذخیرهٔ ضرایب</translation>
    </message>
    <message>
        <source>calibrated at %1–%2 °C</source>
        <translation>کالیبره‌شده در %L1–%L2 °C</translation>
    </message>
    <message>
        <source>this calibration does not record its temperature: the soak&apos;s mean becomes the reference</source>
        <translation>این کالیبراسیون دمای خود را ثبت نکرده است: میانگین دمای ضبط دمایی مرجع می‌شود</translation>
    </message>
    <message>
        <source>%1 samples with temperature</source>
        <translation>%L1 نمونه با دما</translation>
    </message>
    <message>
        <source>%1 has no temperature column: record the soak from a sensor that reports its temperature</source>
        <translation>%L1 ستون دما ندارد: ضبط دمایی را از حسگری انجام دهید که دمای خود را گزارش می‌کند</translation>
    </message>
    <message>
        <source>Open a calibration and a soak recording first.</source>
        <translation>ابتدا یک کالیبراسیون و یک ضبط دمایی باز کنید.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>رد شد: %L1</translation>
    </message>
    <message>
        <source>drift over the soak (RMS): x %1, y %2, z %3 mg; left after compensation: x %4, y %5, z %6 mg</source>
        <translation>رانش در طول ضبط دمایی (RMS): x %L1، y %L2، z %L3 mg؛ باقی‌مانده پس از جبران: x %L4، y %L5، z %L6 mg</translation>
    </message>
    <message>
        <source>Fitted: order %1 over %2–%3 °C from %4 still stretch(es). Save the coefficients to use the compensation.</source>
        <translation>برازش شد: مرتبهٔ %L1 در %L2–%L3 °C از %L4 بازهٔ بی‌حرکتی. برای به‌کاربردن جبران‌سازی، ضرایب را ذخیره کنید.</translation>
    </message>
    <message>
        <source>sensor temperature (°C)</source>
        <translation>دمای حسگر (°C)</translation>
    </message>
    <message>
        <source>drift of the calibrated output (mg)</source>
        <translation>رانش خروجی کالیبره‌شده (mg)</translation>
    </message>
    <message>
        <source>%1 block means</source>
        <translation>میانگین‌های بلوکی %L1</translation>
    </message>
    <message>
        <source>%1 fitted</source>
        <translation>%L1 برازش‌شده</translation>
    </message>
    <message>
        <source>Nothing to save: fit first.</source>
        <translation>چیزی برای ذخیره نیست: ابتدا برازش کنید.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%L1 ذخیره شد</translation>
    </message>
    <message>
        <source>%1 ± %2 %3</source>
        <extracomment>one coefficient of the thermal model: %1 its value (signed), %2 its 1σ, %3 its unit</extracomment>
        <translation>%L1 ± %L2 %L3</translation>
    </message>
    <message>
        <source>thermal model: order %1 about %2 °C, fitted over %3–%4 °C (clamped outside)</source>
        <translation>مدل دمایی: مرتبهٔ %L1 حول %L2 °C، برازش‌شده روی %L3 تا %L4 °C (بیرون از آن محدود می‌شود)</translation>
    </message>
    <message>
        <source>%1: offset drift %2; sensitivity drift %3</source>
        <translation>%L1: رانش آفست %L2؛ رانش حساسیت %L3</translation>
    </message>
    <message>
        <source>%1: offset drift %2</source>
        <translation>%L1: رانش آفست %L2</translation>
    </message>
    <message>
        <source>, </source>
        <comment>between the terms of a drift</comment>
        <translation>، </translation>
    </message>
</context>
<context>
    <name>accelcal::ui::TrialPage</name>
    <message>
        <source>%1 trials recorded, %2 deleted; the next one is proposed after each, until U reaches the target</source>
        <translation>%L1 آزمایش ضبط شد، %L2 حذف شد؛ پس از هر آزمایش، آزمایش بعدی پیشنهاد می‌شود تا U به هدف برسد</translation>
    </message>
    <message>
        <source>Trial %1 (number %2)</source>
        <translation>آزمایش %L1 (شمارهٔ %L2)</translation>
    </message>
    <message>
        <source>The expanded uncertainty U (k = 2) at 1 g, worst orientation, after each trial, and the target</source>
        <translation>عدم‌قطعیت گسترش‌یافتهٔ U (k = ۲) در ۱ g، بدترین جهت، پس از هر آزمون، و هدف</translation>
    </message>
    <message>
        <source>The next trial could not be chosen: %1</source>
        <translation>آزمون بعدی انتخاب نشد: %L1</translation>
    </message>
    <message>
        <source>Choosing the next trial…</source>
        <translation>انتخاب آزمون بعدی…</translation>
    </message>
    <message>
        <source>target %1 mg</source>
        <translation>هدف %L1 mg</translation>
    </message>
    <message>
        <source>Target reached: %1 (%2).</source>
        <translation>به هدف رسید: %L1 (%L2).</translation>
    </message>
    <message>
        <source>Press Next to fit and export the calibration.</source>
        <translation>برای برازش و صدور کالیبراسیون «بعدی» را بزنید.</translation>
    </message>
    <message>
        <source>%1 of recording.</source>
        <translation>%L1 ضبط.</translation>
    </message>
    <message>
        <source> min</source>
        <translation> دقیقه</translation>
    </message>
    <message>
        <source>This fixture cannot reach the target: %1 (%2).</source>
        <translation>این فیکسچر به هدف نمی‌رسد: %L1 (%L2).</translation>
    </message>
    <message>
        <source>Within %1 trials U cannot fall below %2 mg with a %3° fixture. Press Next to fit and export what it gives.</source>
        <translation>در %L1 آزمون، U با فیکسچر %L3 درجه از %L2 mg پایین‌تر نمی‌آید. برای برازش و صدور آنچه می‌دهد «بعدی» را بزنید.</translation>
    </message>
    <message>
        <source>The trials disagree with each other: %1.</source>
        <translation>آزمون‌ها با هم ناسازگارند: %L1.</translation>
    </message>
    <message>
        <source>Press Next: the fit page names the trials to redo.</source>
        <translation>«بعدی» را بزنید: صفحهٔ برازش آزمون‌هایی را که باید تکرار شوند نام می‌برد.</translation>
    </message>
    <message>
        <source>%1, %2: this trial is expected to leave U = %3 mg.</source>
        <translation>%L1، %L2: انتظار می‌رود پس از این آزمون U = %L3 mg شود.</translation>
    </message>
    <message>
        <source>%1, %2: this trial adds most of what the model still needs.</source>
        <translation>%L1، %L2: این آزمون بیشترین چیزی را که مدل هنوز لازم دارد می‌افزاید.</translation>
    </message>
    <message>
        <source>trials</source>
        <translation>آزمون‌ها</translation>
    </message>
    <message>
        <source>U, mg</source>
        <translation>U، mg</translation>
    </message>
    <message numerus="yes">
        <source>Refitting the %n trial(s) so far to find the one that lowers the uncertainty most.</source>
        <translation>
            <numerusform>برازش دوبارهٔ %Ln آزمون تا کنون، برای یافتن آزمونی که عدم‌قطعیت را بیشتر از همه کاهش می‌دهد.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>U = %1 mg after %n trial(s)</source>
        <translation>
            <numerusform>U = %L1 mg پس از %Ln آزمون</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>not determined yet after %n trial(s)</source>
        <translation>
            <numerusform>پس از %Ln آزمون هنوز تعیین نشده</numerusform>
        </translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>آزمون‌ها</translation>
    </message>
    <message>
        <source>Mount the fixture as drawn, then follow the prompts. Enter starts a trial and accepts the caliper reading.</source>
        <translation>فیکسچر را مطابق شکل نصب کنید، سپس دستورها را دنبال کنید. Enter آزمون را شروع می‌کند و خواندن کولیس را می‌پذیرد.</translation>
    </message>
    <message>
        <source>Green after at least 1 s of rest, detected from the data</source>
        <translation>پس از دست‌کم ۱ ثانیه سکون، تشخیص‌داده از داده‌ها، سبز می‌شود</translation>
    </message>
    <message>
        <source>The simulator performs the steps</source>
        <translation>شبیه‌ساز مراحل را انجام می‌دهد</translation>
    </message>
    <message>
        <source>With the built-in simulated sensor: mount the pose and push the carriage automatically</source>
        <translation>با حسگر شبیه‌سازی‌شدهٔ داخلی: وضعیت را نصب و ارابه را خودکار هل می‌دهد</translation>
    </message>
    <message>
        <source>&amp;Start trial</source>
        <translation>&amp;شروع آزمون</translation>
    </message>
    <message>
        <source>The fixture is mounted as drawn: start watching for rest (Enter)</source>
        <translation>فیکسچر مطابق شکل نصب شده است: پایش سکون را آغاز کن (Enter)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>enter reading</source>
        <translation>خواندن را وارد کنید</translation>
    </message>
    <message>
        <source>The distance the carriage moved, read from the caliper (1 to 2000 mm, 0.01 mm resolution); Enter accepts</source>
        <translation>مسافتی که ارابه جابه‌جا شد، خوانده‌شده از کولیس (۱ تا ۲۰۰۰ میلی‌متر، تفکیک‌پذیری ۰٫۰۱ میلی‌متر)؛ Enter می‌پذیرد</translation>
    </message>
    <message>
        <source>&amp;Accept reading</source>
        <translation>&amp;پذیرش خواندن</translation>
    </message>
    <message>
        <source>Store the trial with this caliper reading (Enter)</source>
        <translation>ذخیرهٔ آزمون با این خواندن کولیس (Enter)</translation>
    </message>
    <message>
        <source>&amp;Use anyway</source>
        <translation>&amp;به‌هرحال استفاده شود</translation>
    </message>
    <message>
        <source>Keep the reading although it disagrees with the motion</source>
        <translation>خواندن را نگه دار، هرچند با حرکت هم‌خوانی ندارد</translation>
    </message>
    <message>
        <source>&amp;Redo this trial</source>
        <translation>&amp;تکرار این آزمون</translation>
    </message>
    <message>
        <source>Discard what was recorded for this trial and start it again</source>
        <translation>آنچه برای این آزمون ضبط شده دور ریخته و آزمون از نو شروع شود</translation>
    </message>
    <message>
        <source>&amp;Caliper</source>
        <translation>&amp;کولیس</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>آزمون</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>نوع</translation>
    </message>
    <message>
        <source>Placement</source>
        <translation>جای‌گذاری</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>مسافت</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>کیفیت</translation>
    </message>
    <message>
        <source>Trials recorded so far; select one to redo or delete it</source>
        <translation>آزمون‌های ضبط‌شده تاکنون؛ یکی را برای تکرار یا حذف انتخاب کنید</translation>
    </message>
    <message>
        <source>Re&amp;do selected</source>
        <translation>&amp;تکرار انتخاب‌شده</translation>
    </message>
    <message>
        <source>Record the selected trial again (it is replaced when the new one is accepted)</source>
        <translation>آزمون انتخاب‌شده را دوباره ضبط کن (با پذیرش آزمون جدید جایگزین می‌شود)</translation>
    </message>
    <message>
        <source>De&amp;lete selected</source>
        <translation>&amp;حذف انتخاب‌شده</translation>
    </message>
    <message>
        <source>Remove the selected trial from the session</source>
        <translation>آزمون انتخاب‌شده را از نشست حذف کن</translation>
    </message>
    <message>
        <source>%1 of %2 planned trials recorded, %3 deleted</source>
        <translation>%L1 از %L2 آزمون برنامه‌ریزی‌شده ضبط شد، %L3 حذف شد</translation>
    </message>
    <message>
        <source>All planned trials are recorded.</source>
        <translation>همهٔ آزمون‌های برنامه‌ریزی‌شده ضبط شده‌اند.</translation>
    </message>
    <message>
        <source>Press Next to fit the calibration.</source>
        <translation>برای برازش کالیبراسیون، «بعدی» را بزنید.</translation>
    </message>
    <message>
        <source>Trial %1 (%2 of %3)</source>
        <translation>آزمون %L1 (%L2 از %L3)</translation>
    </message>
    <message>
        <source>Mount: %1. Put the carriage against the left stop, then press Start. You will slide it to the right stop in about %2 s (%3 mm).</source>
        <translation>نصب: %L1. ارابه را به توقف‌گاه چپ بچسبانید، سپس «شروع» را بزنید. آن را در حدود %L2 ثانیه تا توقف‌گاه راست می‌لغزانید (%L3 میلی‌متر).</translation>
    </message>
    <message>
        <source>Mount: %1. Press Start, then hold still for %2 s.</source>
        <translation>نصب: %L1. «شروع» را بزنید، سپس %L2 ثانیه بی‌حرکت نگه دارید.</translation>
    </message>
    <message>
        <source>Press Start (Enter) when the fixture is mounted.</source>
        <translation>وقتی فیکسچر نصب شد، «شروع» (Enter) را بزنید.</translation>
    </message>
    <message>
        <source>No sensor is connected: connect one in the main window.</source>
        <translation>هیچ حسگری وصل نیست: در پنجرهٔ اصلی یکی وصل کنید.</translation>
    </message>
    <message>
        <source>Hold still…</source>
        <translation>بی‌حرکت نگه دارید…</translation>
    </message>
    <message>
        <source>Data flow again.</source>
        <translation>داده‌ها دوباره جریان دارند.</translation>
    </message>
    <message>
        <source>waiting for data</source>
        <translation>در انتظار داده</translation>
    </message>
    <message>
        <source>STILL  (%1 s)</source>
        <translation>ساکن  (%L1 ثانیه)</translation>
    </message>
    <message>
        <source>settling…</source>
        <translation>در حال نشست…</translation>
    </message>
    <message>
        <source>MOVING</source>
        <translation>در حال حرکت</translation>
    </message>
    <message>
        <source>Samples were lost during this trial (the connection dropped); it has to be redone. Every other trial is kept.</source>
        <translation>در این آزمون نمونه‌هایی از دست رفت (اتصال قطع شد)؛ باید دوباره انجام شود. همهٔ آزمون‌های دیگر حفظ می‌شوند.</translation>
    </message>
    <message>
        <source>Slide now: push the carriage smoothly to the right stop.</source>
        <translation>اکنون بلغزانید: ارابه را به‌نرمی تا توقف‌گاه راست هل دهید.</translation>
    </message>
    <message>
        <source>Sliding…</source>
        <translation>در حال لغزش…</translation>
    </message>
    <message>
        <source>Hold still at the stop…</source>
        <translation>در توقف‌گاه بی‌حرکت نگه دارید…</translation>
    </message>
    <message>
        <source>The sensor connection was lost: reconnecting automatically…</source>
        <translation>اتصال حسگر قطع شد: در حال اتصال مجدد خودکار…</translation>
    </message>
    <message>
        <source>The sensor connection failed; connect it again in the main window.</source>
        <translation>اتصال حسگر ناموفق بود؛ آن را دوباره در پنجرهٔ اصلی وصل کنید.</translation>
    </message>
    <message>
        <source>The connection was lost during this trial; redo it when the data flow again. Every other trial is kept.</source>
        <translation>اتصال در این آزمون قطع شد؛ وقتی داده‌ها دوباره جریان یافتند آن را تکرار کنید. همهٔ آزمون‌های دیگر حفظ می‌شوند.</translation>
    </message>
    <message>
        <source>Reconnected: data flow again.</source>
        <translation>دوباره وصل شد: داده‌ها دوباره جریان دارند.</translation>
    </message>
    <message>
        <source>Press Start (Enter) to redo it.</source>
        <translation>برای تکرار آن، «شروع» (Enter) را بزنید.</translation>
    </message>
    <message>
        <source>good</source>
        <translation>خوب</translation>
    </message>
    <message>
        <source>still, noise %1</source>
        <translation>ساکن، نویز %L1</translation>
    </message>
    <message>
        <source>fair</source>
        <translation>متوسط</translation>
    </message>
    <message>
        <source>poor</source>
        <translation>ضعیف</translation>
    </message>
    <message>
        <source>This trial&apos;s data did not show rest → one slide → rest (%1).</source>
        <translation>داده‌های این آزمون الگوی سکون ← یک لغزش ← سکون را نشان نداد (%L1).</translation>
    </message>
    <message>
        <source>The simulator&apos;s caliper reads %1 mm.</source>
        <translation>کولیس شبیه‌ساز %L1 میلی‌متر را نشان می‌دهد.</translation>
    </message>
    <message>
        <source>Read the caliper and type the distance (motion integrated with the nominal scale: about %1 mm). Quality: %2</source>
        <translation>کولیس را بخوانید و مسافت را وارد کنید (حرکت انتگرال‌گیری‌شده با مقیاس اسمی: حدود %L1 میلی‌متر). کیفیت: %L2</translation>
    </message>
    <message>
        <source>Enter the caliper reading: from %1 to %2 mm.</source>
        <translation>خواندن کولیس را وارد کنید: از %L1 تا %L2 میلی‌متر.</translation>
    </message>
    <message>
        <source>%1 mm is far from the %2 mm the motion suggests. Check the reading: Use anyway, or Redo the trial.</source>
        <translation>%L1 میلی‌متر با %L2 میلی‌متر که حرکت نشان می‌دهد فاصلهٔ زیادی دارد. خواندن را بررسی کنید: «به‌هرحال استفاده شود» یا «تکرار آزمون».</translation>
    </message>
    <message>
        <source> (reading confirmed despite the mismatch)</source>
        <translation> (خواندن با وجود ناهمخوانی تأیید شد)</translation>
    </message>
    <message>
        <source>The sensor was not still throughout (%1).</source>
        <translation>حسگر در تمام مدت ساکن نبود (%L1).</translation>
    </message>
    <message>
        <source>Could not save the trial: %1</source>
        <translation>ذخیرهٔ آزمون ممکن نشد: %L1</translation>
    </message>
    <message>
        <source>Trial %1 saved (%2). </source>
        <translation>آزمون %L1 ذخیره شد (%L2). </translation>
    </message>
    <message>
        <source>Could not delete the trial: %1</source>
        <translation>حذف آزمون ممکن نشد: %L1</translation>
    </message>
    <message>
        <source>(resumed)</source>
        <translation>(ادامه‌یافته)</translation>
    </message>
    <message>
        <source>slide</source>
        <translation>لغزش</translation>
    </message>
    <message>
        <source>static</source>
        <translation>ایستا</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%L1 میلی‌متر</translation>
    </message>
    <message>
        <source>No data from the sensor for %1 s: check the cable and the connection. The trial goes on when data arrive.</source>
        <translation>به مدت %L1 ثانیه داده‌ای از حسگر نرسید: کابل و اتصال را بررسی کنید. با رسیدن داده‌ها آزمون ادامه می‌یابد.</translation>
    </message>
    <message>
        <source>Still waiting for rest: make sure nothing touches the fixture or the rail.</source>
        <translation>هنوز در انتظار سکون: مطمئن شوید چیزی به فیکسچر یا ریل تماس ندارد.</translation>
    </message>
    <message>
        <source>No slide detected yet: push the carriage to the right stop, or Redo.</source>
        <translation>هنوز لغزشی تشخیص داده نشده: ارابه را تا توقف‌گاه راست هل دهید، یا تکرار کنید.</translation>
    </message>
    <message>
        <source>The motion goes on: let the carriage rest against the stop.</source>
        <translation>حرکت ادامه دارد: بگذارید ارابه در کنار توقف‌گاه به سکون برسد.</translation>
    </message>
    <message>
        <source>%1: end speed %2 % of peak (noise alone: up to %3 %), sideways %4 % (up to %5 %), noise %6</source>
        <translation>%L1: سرعت پایانی %L2 % از اوج (نوفه به‌تنهایی: تا %L3 %)، جانبی %L4 % (تا %L5 %)، نوفه %L6</translation>
    </message>
    <message>
        <source>The last slide as the fit sees it: rests, the motion detected and the window integrated</source>
        <translation>آخرین لغزش، همان‌گونه که برازش آن را می‌بیند: سکون‌ها، حرکت آشکارشده و پنجره‌ی انتگرال‌گیری</translation>
    </message>
    <message>
        <source>Trial %1 as the fit sees it</source>
        <translation>آزمایش %L1، همان‌گونه که برازش آن را می‌بیند</translation>
    </message>
    <message>
        <source>Trial %1: not rest → one slide → rest</source>
        <translation>آزمایش %L1: نه سکون ← یک لغزش ← سکون</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::VerificationView</name>
    <message>
        <source>Training loss</source>
        <translation>زیان آموزش</translation>
    </message>
    <message>
        <source>Regression</source>
        <translation>رگرسیون</translation>
    </message>
    <message>
        <source>Verification %1</source>
        <translation>راستی‌آزمایی %L1</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>مقایسه</translation>
    </message>
    <message>
        <source>MSE x</source>
        <translation>MSE محور x</translation>
    </message>
    <message>
        <source>MSE y</source>
        <translation>MSE محور y</translation>
    </message>
    <message>
        <source>MSE z</source>
        <translation>MSE محور z</translation>
    </message>
    <message>
        <source>Noise floor x</source>
        <translation>کف نوفه x</translation>
    </message>
    <message>
        <source>Noise floor y</source>
        <translation>کف نوفه y</translation>
    </message>
    <message>
        <source>Noise floor z</source>
        <translation>کف نوفه z</translation>
    </message>
    <message>
        <source>MSE − floor x</source>
        <translation>MSE − کف x</translation>
    </message>
    <message>
        <source>MSE − floor y</source>
        <translation>MSE − کف y</translation>
    </message>
    <message>
        <source>MSE − floor z</source>
        <translation>MSE − کف z</translation>
    </message>
    <message>
        <source>RMS x</source>
        <translation>RMS محور x</translation>
    </message>
    <message>
        <source>RMS y</source>
        <translation>RMS محور y</translation>
    </message>
    <message>
        <source>RMS z</source>
        <translation>RMS محور z</translation>
    </message>
    <message>
        <source>R x</source>
        <translation>R محور x</translation>
    </message>
    <message>
        <source>R y</source>
        <translation>R محور y</translation>
    </message>
    <message>
        <source>R z</source>
        <translation>R محور z</translation>
    </message>
    <message>
        <source>R all</source>
        <translation>R کل</translation>
    </message>
    <message>
        <source>MSE, noise floor and MSE − floor (± 1σ) in (m/s²)², RMS in m/s², on the verification run.</source>
        <translation>MSE، کف نوفه و MSE − کف (± ۱σ) بر حسب (m/s²)²، RMS بر حسب m/s²، روی اجرای راستی‌آزمایی.</translation>
    </message>
    <message>
        <source>Verification run against the table (paper Table 1): MSE in (m/s²)², RMS in m/s², correlation R per axis and pooled.</source>
        <translation>اجرای راستی‌آزمایی در برابر میز (جدول ۱ مقاله): MSE بر حسب (m/s²)²، RMS بر حسب m/s²، همبستگی R برای هر محور و به‌صورت تجمیعی.</translation>
    </message>
    <message>
        <source>Slide calibration vs table</source>
        <translation>کالیبراسیون لغزش در برابر میز</translation>
    </message>
    <message>
        <source>MLP vs table</source>
        <translation>MLP در برابر میز</translation>
    </message>
    <message>
        <source>Slide calibration vs MLP</source>
        <translation>کالیبراسیون لغزش در برابر MLP</translation>
    </message>
    <message>
        <source>table reference</source>
        <translation>مرجع میز</translation>
    </message>
    <message>
        <source>slide calibration</source>
        <translation>کالیبراسیون لغزشی</translation>
    </message>
    <message>
        <source>MLP</source>
        <translation>MLP</translation>
    </message>
    <message>
        <source>%1 ± %2</source>
        <translation>%L1 ± %L2</translation>
    </message>
    <message>
        <source>No noise floor: %1</source>
        <translation>کف نوفه در دست نیست: %L1</translation>
    </message>
    <message>
        <source>a noise model</source>
        <translation>یک مدل نوفه</translation>
    </message>
    <message>
        <source>%1 table tilt holds (%2 samples)</source>
        <translation>%L1 توقف میز در زاویهٔ ثابت (%L2 نمونه)</translation>
    </message>
    <message>
        <source>%1 static trials (%2 samples)</source>
        <translation>%L1 آزمون ایستا (%L2 نمونه)</translation>
    </message>
    <message>
        <source>Noise floor: the MSE the sensor&apos;s noise alone gives, raw σ %1, %2, %3 %4 per sample measured on %5, through the calibration&apos;s Jacobian (≈ T·diag(σ²)·Tᵀ). MSE − floor (± 1σ) is the calibration error; it may be negative within the noise.</source>
        <translation>کف نوفه: MSE ای که نوفهٔ حسگر به‌تنهایی پدید می‌آورد، با σ خام %L1، %L2، %L3 %L4 در هر نمونه که روی %L5 اندازه‌گیری شده و از راه ژاکوبین کالیبراسیون (≈ T·diag(σ²)·Tᵀ) منتقل شده است. MSE − کف (± ۱σ) خطای کالیبراسیون است؛ در حد نوفه ممکن است منفی شود.</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::TargetExportPanel</name>
    <message>
        <source>The calibration in another tool's own parameters, names and signs. Most tools hold only an offset and a scale per axis: the line under the tool says what that leaves uncorrected, against the calibration's own uncertainty U.</source>
        <translation>کالیبراسیون با پارامترها، نام‌ها و علامت‌های خود ابزاری دیگر. بیشتر ابزارها برای هر محور فقط یک آفست و یک مقیاس نگه می‌دارند: سطر زیر نام ابزار می‌گوید این چه مقدار را تصحیح‌نشده باقی می‌گذارد، در مقایسه با عدم قطعیت خود کالیبراسیون، U.</translation>
    </message>
    <message>
        <source>ArduPilot (.param: INS_ACCOFFS, INS_ACCSCAL)</source>
        <translation>ArduPilot (فایل ‎.param: INS_ACCOFFS، INS_ACCSCAL)</translation>
    </message>
    <message>
        <source>PX4 (QGroundControl parameters: CAL_ACC0_*)</source>
        <translation>PX4 (پارامترهای QGroundControl: CAL_ACC0_*)</translation>
    </message>
    <message>
        <source>Betaflight (CLI: acc_calibration)</source>
        <translation>Betaflight (خط فرمان: acc_calibration)</translation>
    </message>
    <message>
        <source>iNav (CLI: acczero, accgain)</source>
        <translation>iNav (خط فرمان: acczero، accgain)</translation>
    </message>
    <message>
        <source>Kalibr (imu.yaml: noise densities)</source>
        <translation>Kalibr (فایل imu.yaml: چگالی‌های نویز)</translation>
    </message>
    <message>
        <source>ROS (sensor_msgs/Imu covariance)</source>
        <translation>ROS (کوواریانس sensor_msgs/Imu)</translation>
    </message>
    <message>
        <source>imucal (Ferraris JSON)</source>
        <translation>imucal (JSON مدل Ferraris)</translation>
    </message>
    <message>
        <source>The tool the calibration is written for, in its own names, units and signs (as accelcal export --to)</source>
        <translation>ابزاری که کالیبراسیون برای آن نوشته می‌شود، با نام‌ها، یکاها و علامت‌های خود آن (مانند accelcal export --to)</translation>
    </message>
    <message>
        <source>Raw units per g the flight controller's driver divides by (empty: the calibration's nominal scale)</source>
        <translation>یکای خام بر g که درایور کنترلر پرواز بر آن تقسیم می‌کند (خالی: مقیاس اسمی کالیبراسیون)</translation>
    </message>
    <message>
        <source>The driver's acc_1G: LSB per g at the range it sets (required)</source>
        <translation>مقدار acc_1G درایور: LSB بر g در بازه‌ای که تنظیم می‌کند (الزامی)</translation>
    </message>
    <message>
        <source>The accelerometer's device id, written as CAL_ACC0_ID and TC_A0_ID (optional: without it PX4 applies slot 0 only to the accelerometer whose id it already holds)</source>
        <translation>شناسهٔ دستگاه شتاب‌سنج که به‌صورت CAL_ACC0_ID و TC_A0_ID نوشته می‌شود (اختیاری: بدون آن PX4 جایگاه ۰ را فقط بر شتاب‌سنجی اعمال می‌کند که شناسه‌اش را از پیش دارد)</translation>
    </message>
    <message>
        <source>The IMU's rate, Hz</source>
        <translation>نرخ IMU، هرتز</translation>
    </message>
    <message>
        <source>The accelerometer's bias random walk, m/s³/√Hz: AccelCal's noise model has none</source>
        <translation>گام تصادفی بایاس شتاب‌سنج، m/s³/√Hz: مدل نویز AccelCal آن را ندارد</translation>
    </message>
    <message>
        <source>The gyroscope's noise density, rad/s/√Hz: AccelCal calibrates no gyroscope</source>
        <translation>چگالی نویز ژیروسکوپ، rad/s/√Hz: AccelCal هیچ ژیروسکوپی را کالیبره نمی‌کند</translation>
    </message>
    <message>
        <source>The gyroscope's bias random walk, rad/s²/√Hz</source>
        <translation>گام تصادفی بایاس ژیروسکوپ، rad/s²/√Hz</translation>
    </message>
    <message>
        <source>The file to write</source>
        <translation>فایلی که نوشته می‌شود</translation>
    </message>
    <message>
        <source>Write an&amp;yway (the file says so on its first lines)</source>
        <translation>با این حال &amp;بنویس (فایل در نخستین سطرهایش این را می‌گوید)</translation>
    </message>
    <message>
        <source>As accelcal export --force: write although the tool leaves more than the calibration's U uncorrected</source>
        <translation>مانند accelcal export --force: نوشتن با آنکه ابزار بیش از U کالیبراسیون را تصحیح‌نشده باقی می‌گذارد</translation>
    </message>
    <message>
        <source>&amp;Write for the tool</source>
        <translation>&amp;نوشتن برای ابزار</translation>
    </message>
    <message>
        <source>&amp;Tool</source>
        <translation>&amp;ابزار</translation>
    </message>
    <message>
        <source>&amp;Nominal scale (raw units per g)</source>
        <translation>&amp;مقیاس اسمی (یکای خام بر g)</translation>
    </message>
    <message>
        <source>Driver's acc_1G (&amp;LSB per g)</source>
        <translation>acc_1G درایور (&amp;LSB بر g)</translation>
    </message>
    <message>
        <source>PX4 &amp;device id</source>
        <translation>&amp;شناسهٔ دستگاه PX4</translation>
    </message>
    <message>
        <source>IMU &amp;rate (Hz)</source>
        <translation>&amp;نرخ IMU (هرتز)</translation>
    </message>
    <message>
        <source>Accelerometer random walk</source>
        <translation>گام تصادفی شتاب‌سنج</translation>
    </message>
    <message>
        <source>Gyroscope noise density</source>
        <translation>چگالی نویز ژیروسکوپ</translation>
    </message>
    <message>
        <source>Gyroscope random walk</source>
        <translation>گام تصادفی ژیروسکوپ</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;فایل</translation>
    </message>
    <message>
        <source>the calibration's: %1</source>
        <translation>مقدار کالیبراسیون: %L1</translation>
    </message>
    <message>
        <source>required: the calibration states none</source>
        <translation>الزامی: کالیبراسیون مقداری بیان نمی‌کند</translation>
    </message>
    <message>
        <source>Give %1.</source>
        <translation>%L1 را وارد کنید.</translation>
    </message>
    <message>
        <source>%1 is not a positive number: give %2.</source>
        <translation>%L1 عدد مثبت نیست: %L2 را وارد کنید.</translation>
    </message>
    <message>
        <source>the nominal scale, the raw units per g the flight controller's driver divides by</source>
        <translation>مقیاس اسمی، یعنی یکای خام بر g که درایور کنترلر پرواز بر آن تقسیم می‌کند</translation>
    </message>
    <message>
        <source>the driver's acc_1G, its LSB per g at the range it sets</source>
        <translation>مقدار acc_1G درایور، یعنی LSB بر g در بازه‌ای که تنظیم می‌کند</translation>
    </message>
    <message>
        <source>the accelerometer's PX4 device id</source>
        <translation>شناسهٔ دستگاه PX4 شتاب‌سنج</translation>
    </message>
    <message>
        <source>%1 is not a device id (a whole number up to 4294967295).</source>
        <translation>%L1 شناسهٔ دستگاه نیست (عددی صحیح تا ۴۲۹۴۹۶۷۲۹۵).</translation>
    </message>
    <message>
        <source>the IMU's rate in Hz</source>
        <translation>نرخ IMU بر حسب هرتز</translation>
    </message>
    <message>
        <source>the accelerometer's bias random walk (AccelCal measures none)</source>
        <translation>گام تصادفی بایاس شتاب‌سنج (AccelCal آن را اندازه نمی‌گیرد)</translation>
    </message>
    <message>
        <source>the gyroscope's noise density (AccelCal calibrates no gyroscope)</source>
        <translation>چگالی نویز ژیروسکوپ (AccelCal هیچ ژیروسکوپی را کالیبره نمی‌کند)</translation>
    </message>
    <message>
        <source>the gyroscope's bias random walk</source>
        <translation>گام تصادفی بایاس ژیروسکوپ</translation>
    </message>
    <message>
        <source>Kalibr's imu.yaml carries no correction: it holds the noise of data that AccelCal has calibrated.</source>
        <translation>فایل imu.yaml برای Kalibr هیچ تصحیحی در خود ندارد: نویز داده‌هایی را نگه می‌دارد که AccelCal کالیبره کرده است.</translation>
    </message>
    <message>
        <source>The ROS covariance carries no correction: it is the noise and the calibration's uncertainty of data that AccelCal has calibrated.</source>
        <translation>کوواریانس ROS هیچ تصحیحی در خود ندارد: نویز و عدم قطعیت کالیبراسیونِ داده‌هایی است که AccelCal کالیبره کرده است.</translation>
    </message>
    <message>
        <source>scale, cross-axis and nonlinearity</source>
        <translation>مقیاس، محور متقاطع و غیرخطی بودن</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>غیرخطی بودن</translation>
    </message>
    <message>
        <source>cross-axis and nonlinearity</source>
        <translation>محور متقاطع و غیرخطی بودن</translation>
    </message>
    <message>
        <source>The tool's correction leaves %1 mg (worst at 1 g, over %2 to %3 °C) of %4 and of the thermal drift it does not carry uncorrected.</source>
        <translation>تصحیح این ابزار %L1 mg (بدترین حالت در ۱ g، در گسترهٔ %L2 تا %L3 °C) از %L4 و از رانش دمایی‌ای که در خود ندارد را تصحیح‌نشده باقی می‌گذارد.</translation>
    </message>
    <message>
        <source>The tool's correction leaves %1 mg (worst at 1 g) of %2 uncorrected.</source>
        <translation>تصحیح این ابزار %L1 mg (بدترین حالت در ۱ g) از %L2 را تصحیح‌نشده باقی می‌گذارد.</translation>
    </message>
    <message>
        <source>The calibration states no expanded uncertainty U to judge it against: not written unless “Write anyway” is ticked.</source>
        <translation>کالیبراسیون عدم قطعیت گسترش‌یافتهٔ U ای بیان نمی‌کند که این با آن سنجیده شود: تا «با این حال بنویس» علامت نخورد، چیزی نوشته نمی‌شود.</translation>
    </message>
    <message>
        <source>That is within the calibration's own U = %1 mg (k = %2).</source>
        <translation>این مقدار در محدودهٔ U خود کالیبراسیون است: U = %L1 mg (k = %L2).</translation>
    </message>
    <message>
        <source>That is more than the calibration's own U = %1 mg (k = %2): not written unless “Write anyway” is ticked.</source>
        <translation>این مقدار بیش از U خود کالیبراسیون است، U = %L1 mg (k = %L2): تا «با این حال بنویس» علامت نخورد، چیزی نوشته نمی‌شود.</translation>
    </message>
    <message>
        <source>There is no calibration to write yet.</source>
        <translation>هنوز کالیبراسیونی برای نوشتن وجود ندارد.</translation>
    </message>
    <message>
        <source>Nothing was written: %1</source>
        <translation>چیزی نوشته نشد: %L1</translation>
    </message>
    <message>
        <source>Refused: nothing was written to %1 (see the line above; tick “Write anyway” to write it marked).</source>
        <translation>رد شد: چیزی در %L1 نوشته نشد (سطر بالا را ببینید؛ برای نوشتن آن با نشانه، «با این حال بنویس» را علامت بزنید).</translation>
    </message>
    <message>
        <source>give the file to write</source>
        <translation>فایلی را که باید نوشته شود وارد کنید</translation>
    </message>
    <message>
        <source>Written %1 for %2.</source>
        <translation>%L1 برای %L2 نوشته شد.</translation>
    </message>
</context>
<context>
    <name>accelcal::ui::FirmwarePage</name>
    <message>
        <source>, ±%1 g</source>
        <translation>، ±%L1 g</translation>
    </message>
    <message>
        <source>, %1 counts/g, %2 Hz</source>
        <translation>، %L1 شمارش بر g، %L2 هرتز</translation>
    </message>
    <message>
        <source>, firmware %1</source>
        <translation>، فرم‌ور %L1</translation>
    </message>
    <message>
        <source>AccelCal's firmware for the part on your board (firmware/ in the source, as accelcal firmware lists it)</source>
        <translation>فرم‌ور AccelCal برای قطعهٔ روی برد شما (پوشهٔ firmware/ در کد منبع، همان‌طور که accelcal firmware فهرست می‌کند)</translation>
    </message>
    <message>
        <source>The board's serial port, as the commands below use it</source>
        <translation>درگاه سریال برد، همان‌طور که فرمان‌های زیر به کار می‌برند</translation>
    </message>
    <message>
        <source>A part on an Arduino Uno or Nano becomes a sensor AccelCal recognises by itself: flash the program for it, connect its serial port in the Connection panel, and the session page fills in the part, units and nominal scale from the line it prints first.</source>
        <translation>قطعه‌ای روی Arduino Uno یا Nano به حسگری تبدیل می‌شود که AccelCal خودش آن را می‌شناسد: برنامهٔ آن را روی برد بنویسید، درگاه سریالش را در پنل اتصال وصل کنید، و صفحهٔ جلسه قطعه، یکاها و مقیاس اسمی را از نخستین سطری که چاپ می‌کند پر می‌کند.</translation>
    </message>
    <message>
        <source>&amp;Program</source>
        <translation>&amp;برنامه</translation>
    </message>
    <message>
        <source>Serial &amp;port</source>
        <translation>&amp;درگاه سریال</translation>
    </message>
    <message>
        <source>Part: %1. Serial link: %2 baud. I²C address %3.</source>
        <translation>قطعه: %L1. پیوند سریال: %L2 باود. نشانی I²C: %L3.</translation>
    </message>
    <message>
        <source>1. Wiring</source>
        <translation>۱. سیم‌کشی</translation>
    </message>
    <message>
        <source>Board pin</source>
        <translation>پایهٔ برد</translation>
    </message>
    <message>
        <source>Arduino Uno / Nano pin</source>
        <translation>پایهٔ Arduino Uno / Nano</translation>
    </message>
    <message>
        <source>VCC takes 5 V on a breakout board with its own regulator (GY-521, GY-291, Adafruit's); a bare part needs 3.3 V. Mount the board rigidly on the fixture and keep the wires short.</source>
        <translation>روی بردی که رگولاتور خود را دارد (GY-521، GY-291، بردهای Adafruit) پایهٔ VCC ولتاژ ۵ ولت می‌گیرد؛ قطعهٔ بدون برد به ۳٫۳ ولت نیاز دارد. برد را محکم روی فیکسچر ببندید و سیم‌ها را کوتاه نگه دارید.</translation>
    </message>
    <message>
        <source>2. Build and flash</source>
        <translation>۲. ساختن و نوشتن روی برد</translation>
    </message>
    <message>
        <source>From the source folder, with gcc-avr, avr-libc and avrdude installed (a Nano with the old bootloader: add BAUD=57600):</source>
        <translation>از پوشهٔ کد منبع، با gcc-avr، avr-libc و avrdude نصب‌شده (برای Nano با بوت‌لودر قدیمی: BAUD=57600 را بیفزایید):</translation>
    </message>
    <message>
        <source>No built program was found beside this AccelCal: build it as above.</source>
        <translation>برنامهٔ ساخته‌شده‌ای کنار این AccelCal پیدا نشد: آن را مانند بالا بسازید.</translation>
    </message>
    <message>
        <source>Or flash the program this AccelCal carries:</source>
        <translation>یا برنامه‌ای را که همراه این AccelCal است روی برد بنویسید:</translation>
    </message>
    <message>
        <source>The Arduino IDE has no project for this plain avr-libc program: flash the .hex with the avrdude it ships, as above (its verbose upload output shows its own avrdude command).</source>
        <translation>محیط Arduino IDE پروژه‌ای برای این برنامهٔ سادهٔ avr-libc ندارد: فایل ‎.hex را با avrdude همراه آن، مانند بالا، روی برد بنویسید (خروجی مفصل بارگذاری آن، فرمان avrdude خودش را نشان می‌دهد).</translation>
    </message>
    <message>
        <source>3. Connect</source>
        <translation>۳. اتصال</translation>
    </message>
    <message>
        <source>In the Connection panel choose Serial, this port and %1 baud. The program's first line, which AccelCal reads to fill in the session, is:</source>
        <translation>در پنل اتصال، سریال، همین درگاه و %L1 باود را برگزینید. نخستین سطر برنامه، که AccelCal برای پر کردن جلسه می‌خواند، این است:</translation>
    </message>
    <message>
        <source>No source is connected.</source>
        <translation>هیچ منبعی وصل نیست.</translation>
    </message>
    <message>
        <source>The connected device runs this program: %1.</source>
        <translation>دستگاه وصل‌شده همین برنامه را اجرا می‌کند: %L1.</translation>
    </message>
    <message>
        <source>The connected device runs %1 (%2), not the program shown.</source>
        <translation>دستگاه وصل‌شده برنامهٔ %L1 (%L2) را اجرا می‌کند، نه برنامهٔ نشان‌داده‌شده را.</translation>
    </message>
    <message>
        <source>The connected device says it is %1: not one of AccelCal's programs as this version knows them (an older or newer firmware?).</source>
        <translation>دستگاه وصل‌شده می‌گوید %L1 است: این یکی از برنامه‌های AccelCal که این نسخه می‌شناسد نیست (فرم‌وری قدیمی‌تر یا تازه‌تر؟).</translation>
    </message>
    <message>
        <source>The connected source has sent no identification line. AccelCal's firmware sends it when the port opens; the built-in simulator sends none.</source>
        <translation>منبع وصل‌شده هیچ سطر شناسایی‌ای نفرستاده است. فرم‌ور AccelCal آن را هنگام باز شدن درگاه می‌فرستد؛ شبیه‌ساز داخلی هیچ سطری نمی‌فرستد.</translation>
    </message>
</context>
<context>
    <name>DiagnosisText</name>
    <message>
        <source>expected %1 columns (%2), found %3</source>
        <extracomment>a bad line of a recording. %1: the columns a line needs; %2: their names (t,ex,ey,ez); %3: the fields found</extracomment>
        <translation>%1 ستون (%2) انتظار می‌رفت، %3 پیدا شد</translation>
    </message>
    <message>
        <source>column %1: value %2 is out of range</source>
        <extracomment>a bad line of a recording. %1: the column's name; %2: the field (quoted)</extracomment>
        <translation>ستون %1: مقدار %2 بیرون از بازه است</translation>
    </message>
    <message>
        <source>column %1: %2 is not a number</source>
        <extracomment>a bad line of a recording. %1: the column's name; %2: the field (quoted)</extracomment>
        <translation>ستون %1: %2 عدد نیست</translation>
    </message>
    <message>
        <source>column %1: value is NaN, which no sensor reports</source>
        <extracomment>a bad line of a recording. %1: the column's name</extracomment>
        <translation>ستون %1: مقدار «نا‌عدد» است، که هیچ حسگری گزارش نمی‌کند</translation>
    </message>
    <message>
        <source>column %1: value is infinite, which no sensor reports</source>
        <extracomment>a bad line of a recording. %1: the column's name</extracomment>
        <translation>ستون %1: مقدار بی‌نهایت است، که هیچ حسگری گزارش نمی‌کند</translation>
    </message>
    <message>
        <source>column %1: value %2 is beyond ±%3, which no sensor reports</source>
        <extracomment>a bad line of a recording. %1: the column's name; %2: the value; %3: the largest a sensor reports</extracomment>
        <translation>ستون %1: مقدار %2 فراتر از ±%3 است، که هیچ حسگری گزارش نمی‌کند</translation>
    </message>
    <message>
        <source>column %1: %2 °C is outside %3…%4 °C, which no accelerometer reports (a wrong column, or a raw register not converted to °C?)</source>
        <extracomment>a bad line of a recording. %1: the column's name (temp_c); %2: the value, °C; %3, %4: the range an accelerometer reports, °C</extracomment>
        <translation>ستون %1: %2 °C بیرون از %3…%4 °C است، که هیچ شتاب‌سنجی گزارش نمی‌کند (ستونی نادرست، یا ثبات خامی که به °C تبدیل نشده است؟)</translation>
    </message>
    <message>
        <source>mixed separators: commas in a whitespace-separated file</source>
        <extracomment>a bad line of a recording; no numbers</extracomment>
        <translation>جداکننده‌های درهم: ویرگول در پرونده‌ای که با فاصله جدا شده است</translation>
    </message>
    <message>
        <source>trailing comma after the last column</source>
        <extracomment>a bad line of a recording; no numbers</extracomment>
        <translation>ویرگول اضافه پس از آخرین ستون</translation>
    </message>
    <message>
        <source>expected a comma after column %1</source>
        <extracomment>a bad line of a recording. %1: the column's name</extracomment>
        <translation>پس از ستون %1 ویرگول انتظار می‌رفت</translation>
    </message>
    <message>
        <source>expected the header “%1”, found %2</source>
        <extracomment>a recording's bad header. %1: the header expected (t,ex,ey,ez); %2: the line found (quoted)</extracomment>
        <translation>سرآیند «%1» انتظار می‌رفت، %2 پیدا شد</translation>
    </message>
    <message>
        <source>the header has more than the 4 columns %1</source>
        <extracomment>a recording's bad header. %1: the header expected (t,ex,ey,ez)</extracomment>
        <translation>سرآیند بیش از ۴ ستون %1 دارد</translation>
    </message>
    <message>
        <source>the header has more than the 4 columns %1 and the optional %2</source>
        <extracomment>a recording's bad header. %1: the header expected (t,ex,ey,ez); %2: the optional fifth column (temp_c)</extracomment>
        <translation>سرآیند بیش از ۴ ستون %1 و ستون اختیاری %2 دارد</translation>
    </message>
    <message>
        <source>the window holds only %1 samples</source>
        <extracomment>why a trial was rejected. %1: the samples in the trial's window</extracomment>
        <translation>پنجرهٔ آزمایش تنها %1 نمونه دارد</translation>
    </message>
    <message>
        <source>not still: motion at t = %1–%2 s (a static trial must be still throughout)</source>
        <extracomment>why a static trial was rejected. %1, %2: when the motion starts and ends, s</extracomment>
        <translation>ساکن نبود: حرکت در t = %1 تا %2 s (آزمایش ایستا باید از آغاز تا پایان ساکن بماند)</translation>
    </message>
    <message>
        <source>no motion found between t = %1 and %2 s: the mean never leaves the rest mean by more than %3σ (χ² %4 of %5 needed) and the variance never rises above %6× the rest noise</source>
        <extracomment>why a slide was rejected. %1, %2: the trial's window, s; %3: the largest deviation of the mean, σ; %4: its χ²; %5: the χ² that detects motion; %6: the variance factor that detects motion</extracomment>
        <translation>میان t = %1 و %2 s حرکتی پیدا نشد: میانگین هرگز بیش از %3σ از میانگین سکون دور نمی‌شود (χ² برابر %4، در حالی که %5 لازم است) و واریانس هرگز از %6 برابر نویز سکون بالاتر نمی‌رود</translation>
    </message>
    <message>
        <source>two separate motion bursts, at t = %1–%2 s and %3–%4 s: one slide per trial</source>
        <extracomment>why a slide was rejected. %1, %2: when the first burst starts and ends, s; %3, %4: the second's, s</extracomment>
        <translation>دو حرکت جدا از هم، در t = %1 تا %2 s و %3 تا %4 s: در هر آزمایش تنها یک لغزش</translation>
    </message>
    <message>
        <source>the motion touches the start of the window (t = %1 s): the trial must begin at rest</source>
        <extracomment>why a slide was rejected. %1: the window's start, s</extracomment>
        <translation>حرکت به آغاز پنجره می‌رسد (t = %1 s): آزمایش باید در حال سکون آغاز شود</translation>
    </message>
    <message>
        <source>the motion touches the end of the window (t = %1 s): the trial must end at rest</source>
        <extracomment>why a slide was rejected. %1: the window's end, s</extracomment>
        <translation>حرکت به پایان پنجره می‌رسد (t = %1 s): آزمایش باید در حال سکون پایان یابد</translation>
    </message>
    <message>
        <source>no rest before the slide: only %1 s of stillness before t = %2 s (at least %3 s needed)</source>
        <extracomment>why a slide was rejected. %1: the stillness before the slide, s; %2: when the slide starts, s; %3: the stillness needed, s</extracomment>
        <translation>پیش از لغزش سکونی نیست: تنها %1 s سکون پیش از t = %2 s (دست‌کم %3 s لازم است)</translation>
    </message>
    <message>
        <source>no rest after the slide: only %1 s of stillness after t = %2 s (at least %3 s needed)</source>
        <extracomment>why a slide was rejected. %1: the stillness after the slide, s; %2: when the slide ends, s; %3: the stillness needed, s</extracomment>
        <translation>پس از لغزش سکونی نیست: تنها %1 s سکون پس از t = %2 s (دست‌کم %3 s لازم است)</translation>
    </message>
    <message>
        <source>fixture face %1 up: hold still</source>
        <extracomment>a planned trial's instruction. %1: the fixture face up (+x … −z)</extracomment>
        <translation>وجه %1 فیکسچر رو به بالا: ساکن نگه دارید</translation>
    </message>
    <message>
        <source>fixture face %1 up, axis %2 along the rail</source>
        <extracomment>a planned trial's instruction. %1: the fixture face up; %2: the fixture axis along the rail</extracomment>
        <translation>وجه %1 فیکسچر رو به بالا، محور %2 در امتداد ریل</translation>
    </message>
    <message>
        <source>45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning left</source>
        <extracomment>a planned slide on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵°، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل، متمایل به چپ</translation>
    </message>
    <message>
        <source>45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning right</source>
        <extracomment>a planned slide on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵°، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل، متمایل به راست</translation>
    </message>
    <message>
        <source>45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge leaning forward</source>
        <extracomment>a candidate slide on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵°، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل، گُوِه متمایل به جلو</translation>
    </message>
    <message>
        <source>45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge leaning sideways</source>
        <extracomment>a candidate slide on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵°، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل، گُوِه متمایل به پهلو</translation>
    </message>
    <message>
        <source>45° wedge leaning forward, fixture face %1 on the wedge, axis %2 along the rail: hold still</source>
        <extracomment>a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵° متمایل به جلو، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل: ساکن نگه دارید</translation>
    </message>
    <message>
        <source>45° wedge leaning backward, fixture face %1 on the wedge, axis %2 along the rail: hold still</source>
        <extracomment>a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵° متمایل به عقب، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل: ساکن نگه دارید</translation>
    </message>
    <message>
        <source>45° wedge leaning sideways, fixture face %1 on the wedge, axis %2 along the rail: hold still</source>
        <extracomment>a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2: the fixture axis along the rail</extracomment>
        <translation>گُوِهٔ ۴۵° متمایل به پهلو، وجه %1 فیکسچر روی گُوِه، محور %2 در امتداد ریل: ساکن نگه دارید</translation>
    </message>
    <message>
        <source>%1, a brisk push</source>
        <extracomment>a fast slide (the dynamic plan). %1: the slide's instruction (the sentences above)</extracomment>
        <translation>%1، با یک هُل تند</translation>
    </message>
    <message>
        <source>as recorded</source>
        <extracomment>a resumed trial's instruction when its placement is a rotation matrix</extracomment>
        <translation>همان‌گونه که ثبت شده است</translation>
    </message>
    <message>
        <source>%1: the last line has no line end (a torn write?) and was ignored</source>
        <extracomment>a note on a recording. %1: the file and line (file:line)</extracomment>
        <translation>%1: خط آخر پایان خط ندارد (نوشتنی نیمه‌کاره؟) و نادیده گرفته شد</translation>
    </message>
    <message>
        <source>%1: the device comment could not be read (%2) and was ignored</source>
        <extracomment>a note on a recording. %1: the file and line (file:line); %2: why (the parser's words, in English)</extracomment>
        <translation>%1: توضیح دستگاه خوانده نشد (%2) و نادیده گرفته شد</translation>
    </message>
    <message>
        <source>trial %1: window end %2 s clipped to the recording's first sample at %3 s</source>
        <extracomment>a note on a session. %1: the trial's id (quoted); %2: the window end given, s; %3: the first sample's t, s</extracomment>
        <translation>آزمایش %1: پایان پنجره در %2 s به نخستین نمونهٔ ضبط در %3 s بریده شد</translation>
    </message>
    <message>
        <source>trial %1: window end %2 s clipped to the recording's last sample at %3 s</source>
        <extracomment>a note on a session. %1: the trial's id (quoted); %2: the window end given, s; %3: the last sample's t, s</extracomment>
        <translation>آزمایش %1: پایان پنجره در %2 s به آخرین نمونهٔ ضبط در %3 s بریده شد</translation>
    </message>
    <message>
        <source>the initial rest varies far more than white noise would (q99/median = %1): was the sensor really still? Check the initial-rest duration</source>
        <extracomment>a note of the static detection. %1: the 99th percentile of the rest's window variance over its median</extracomment>
        <translation>سکون آغازین بسیار بیش از نویز سفید تغییر می‌کند (q۹۹/میانه = %1): آیا حسگر واقعاً ساکن بود؟ مدت سکون آغازین را بررسی کنید</translation>
    </message>
    <message>
        <source>the initial rest shows no noise at all: the threshold uses the numerical floor of the rolling variance instead</source>
        <extracomment>a note of the static detection; no numbers</extracomment>
        <translation>سکون آغازین هیچ نویزی نشان نمی‌دهد: آستانه به جای آن از کف عددی واریانس غلتان استفاده می‌کند</translation>
    </message>
    <message>
        <source>motion inside the initial rest: its longest still part (%1 s) is used</source>
        <extracomment>a note of the static detection. %1: the longest still part's duration, s</extracomment>
        <translation>حرکت درون سکون آغازین: بلندترین بخش ساکن آن (%1 s) به کار رفته است</translation>
    </message>
    <message>
        <source>T is singular: the model does not invert</source>
        <extracomment>why the datasheet figures are not available; no numbers</extracomment>
        <translation>T منفرد است: مدل وارون‌پذیر نیست</translation>
    </message>
    <message>
        <source>no raw reading gives zero specific force (the model does not invert near 0 g)</source>
        <extracomment>why the datasheet figures are not available; no numbers</extracomment>
        <translation>هیچ خوانش خامی نیروی ویژهٔ صفر نمی‌دهد (مدل نزدیک ۰ g وارون‌پذیر نیست)</translation>
    </message>
    <message>
        <source>the model's sensitivity matrix has a zero diagonal entry</source>
        <extracomment>why the datasheet figures are not available; no numbers</extracomment>
        <translation>ماتریس حساسیت مدل یک درایهٔ قطری صفر دارد</translation>
    </message>
    <message>
        <source>the figures' uncertainty could not be propagated (the model does not invert near its fitted value)</source>
        <extracomment>why the datasheet figures are not available; no numbers</extracomment>
        <translation>عدم‌قطعیت شاخص‌ها قابل انتشار نبود (مدل نزدیک مقدار برازش‌شده‌اش وارون‌پذیر نیست)</translation>
    </message>
    <message>
        <source>%1 (as the file recorded it)</source>
        <extracomment>why the datasheet figures are not available, as an older coefficients file recorded it. %1: that text (English)</extracomment>
        <translation>%1 (همان‌گونه که پرونده ثبت کرده است)</translation>
    </message>
    <message>
        <source>is a socket, not a %1</source>
        <extracomment>why a file cannot be read. %1: the kind of file expected (samples file, …)</extracomment>
        <translation>یک سوکت است، نه یک %1</translation>
    </message>
    <message>
        <source>cannot open the %1 for reading (%2)</source>
        <extracomment>why a file cannot be read. %1: the kind of file expected; %2: the system's reason (English)</extracomment>
        <translation>%1 را نمی‌توان برای خواندن باز کرد (%2)</translation>
    </message>
    <message>
        <source>cannot read the %1 (%2)</source>
        <extracomment>why a file cannot be read. %1: the kind of file expected; %2: the system's reason (English)</extracomment>
        <translation>%1 را نمی‌توان خواند (%2)</translation>
    </message>
    <message>
        <source>is a folder, not a %1</source>
        <extracomment>why a file cannot be read. %1: the kind of file expected</extracomment>
        <translation>یک پوشه است، نه یک %1</translation>
    </message>
    <message>
        <source>is a FIFO that no program wrote to in %1 s: nothing to read (start the program that writes it first)</source>
        <extracomment>why a file cannot be read. %1: how long it was waited for, s</extracomment>
        <translation>یک صف نام‌دار است که هیچ برنامه‌ای در %1 s در آن ننوشت: چیزی برای خواندن نیست (نخست برنامه‌ای را که در آن می‌نویسد آغاز کنید)</translation>
    </message>
    <message>
        <source>read error: the %1 could not be read completely (%2)</source>
        <extracomment>why a file cannot be read. %1: the kind of file expected; %2: the system's reason (English)</extracomment>
        <translation>خطای خواندن: %1 را نمی‌توان به‌طور کامل خواند (%2)</translation>
    </message>
    <message>
        <source>is larger than %1 MB: this is not a %2</source>
        <extracomment>why a file cannot be read. %1: the largest such file, MB; %2: the kind of file expected</extracomment>
        <translation>بزرگ‌تر از %1 MB است: این یک %2 نیست</translation>
    </message>
    <message>
        <source>malformed JSON: %1</source>
        <extracomment>why a JSON file cannot be read. %1: the JSON parser's reason (English)</extracomment>
        <translation>جی‌سان نادرست: %1</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <extracomment>why a JSON file cannot be read; no numbers</extracomment>
        <translation>در بالاترین سطح یک شیء جی‌سان انتظار می‌رفت</translation>
    </message>
    <message>
        <source>no header and no samples: the file is empty</source>
        <extracomment>why a recording cannot be read; no numbers</extracomment>
        <translation>نه سرآیند دارد و نه نمونه: پرونده خالی است</translation>
    </message>
    <message>
        <source>the file has a header but no samples</source>
        <extracomment>why a recording cannot be read; no numbers</extracomment>
        <translation>پرونده سرآیند دارد ولی نمونه ندارد</translation>
    </message>
    <message>
        <source>t = %1 repeats the previous sample's t = %2 (line %3): t must be strictly increasing</source>
        <extracomment>why a recording cannot be read. %1: the sample's t, s; %2: the previous sample's t, s; %3: the previous sample's line</extracomment>
        <translation>t = %1 همان t = %2 نمونهٔ پیشین (خط %3) را تکرار می‌کند: t باید اکیداً صعودی باشد</translation>
    </message>
    <message>
        <source>t = %1 goes back before the previous sample's t = %2 (line %3): t must be strictly increasing</source>
        <extracomment>why a recording cannot be read. %1: the sample's t, s; %2: the previous sample's t, s; %3: the previous sample's line</extracomment>
        <translation>t = %1 به پیش از t = %2 نمونهٔ پیشین (خط %3) بازمی‌گردد: t باید اکیداً صعودی باشد</translation>
    </message>
    <message>
        <source>a line longer than %1 bytes: this is not a samples file (a samples line is under 200 bytes, a comment under %2)</source>
        <extracomment>why a recording cannot be read. %1, %2: the longest line allowed, bytes (the same number twice)</extracomment>
        <translation>خطی بلندتر از %1 بایت: این پرونده‌ای از نمونه‌ها نیست (هر خط نمونه کمتر از ۲۰۰ بایت است و هر توضیح کمتر از %2)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <extracomment>a file that cannot be read. %1: the file (with its line, or a JSON path); %2: why</extracomment>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 of %2 trials were rejected: the rest were too few to trust</source>
        <extracomment>%1: trials rejected; %2: trials in the session</extracomment>
        <translation>%1 آزمایش از %2 آزمایش کنار گذاشته شد: آزمایش‌های باقی‌مانده برای اعتماد بسیار کم‌اند</translation>
    </message>
    <message>
        <source>the trials disagree with each other: χ²/dof = %1 (at most %2 expected) after weighting by noise, placement precision and model error</source>
        <extracomment>%1: χ²/dof of the fit; %2: the largest expected</extracomment>
        <translation>آزمایش‌ها با یکدیگر سازگار نیستند: پس از وزن‌دهی بر پایهٔ نویز، دقت جای‌گذاری و خطای مدل، χ²/dof = %1 است (حداکثر %2 انتظار می‌رفت)</translation>
    </message>
    <message>
        <source>the %1 sensitivity is %2 units per g, %3 % from the nominal %4: no part is that far off its datasheet (a wrong range setting, wrong caliper readings or wrong placements)</source>
        <extracomment>%1: the axis (x, y or z); %2: its sensitivity, raw units per g; %3: its deviation from the nominal, % (signed); %4: the nominal, raw units per g</extracomment>
        <translation>حساسیت محور %1 برابر %2 یکا بر g است، یعنی %3 % دور از مقدار اسمی %4: هیچ قطعه‌ای تا این اندازه از دیتاشیت خود دور نیست (تنظیم بازهٔ نادرست، خوانش‌های نادرست کولیس یا جای‌گذاری‌های نادرست)</translation>
    </message>
    <message>
        <source>the rests disagree with the fitted model by %1 m/s² RMS (more than %2 % of g): placements entered wrongly, or the fixture moved during a rest</source>
        <extracomment>%1: RMS of the static residuals, m/s²; %2: the limit, % of g</extracomment>
        <translation>حالت‌های سکون با مدل برازش‌شده به اندازهٔ %1 m/s² (RMS) ناسازگارند (بیش از %2 % از g): جای‌گذاری‌ها نادرست وارد شده‌اند، یا فیکسچر در هنگام سکون جابه‌جا شده است</translation>
    </message>
    <message>
        <source>the rests disagree with the model by %1 m/s² (1σ) beyond their noise (more than %2 % of g)</source>
        <extracomment>%1: the static model error, m/s²; %2: the limit, % of g</extracomment>
        <translation>حالت‌های سکون فراتر از نویز خود به اندازهٔ %1 m/s² (۱σ) با مدل ناسازگارند (بیش از %2 % از g)</translation>
    </message>
    <message>
        <source>the placements disagree with the rests by more than a fixture allows (estimated precision ran into its %1° limit)</source>
        <extracomment>%1: the upper limit of the estimated fixture precision, degrees</extracomment>
        <translation>جای‌گذاری‌ها بیش از آنچه یک فیکسچر اجازه می‌دهد با حالت‌های سکون ناسازگارند (دقت برآوردشده به حد %1° خود رسید)</translation>
    </message>
    <message>
        <source>the slides pull the fit %1 m/s² away from what the rests alone say (at most %2 m/s² expected): the caliper readings or the slides' placements disagree with gravity</source>
        <extracomment>%1: the largest change on the 1 g sphere, m/s²; %2: the largest expected, m/s²</extracomment>
        <translation>لغزش‌ها برازش را %1 m/s² از آنچه حالت‌های سکون به‌تنهایی می‌گویند دور می‌کنند (حداکثر %2 m/s² انتظار می‌رفت): خوانش‌های کولیس یا جای‌گذاری لغزش‌ها با گرانش سازگار نیستند</translation>
    </message>
    <message>
        <source>the fit did not converge in %1 iterations</source>
        <extracomment>%1: the iterations made</extracomment>
        <translation>برازش در %1 تکرار همگرا نشد</translation>
    </message>
    <message>
        <source>check that the session's placements and caliper readings belong to this recording</source>
        <extracomment>advice after the reasons; no numbers</extracomment>
        <translation>بررسی کنید که جای‌گذاری‌ها و خوانش‌های کولیس جلسه متعلق به همین ضبط باشند</translation>
    </message>
    <message>
        <source>the trials that disagree most are %L: redo them</source>
        <extracomment>%L: the trials, worst first, each "id (residual σ)"</extracomment>
        <translation>ناسازگارترین آزمایش‌ها اینها هستند: %L؛ آنها را دوباره انجام دهید</translation>
    </message>
    <message>
        <source>%1 (%2σ)</source>
        <extracomment>%1: the trial's id; %2: its normalised residual, σ</extracomment>
        <translation>%1 (%2σ)</translation>
    </message>
    <message>
        <source>no single trial disagrees by more than %1σ</source>
        <extracomment>%1: the threshold above which a trial is flagged, σ</extracomment>
        <translation>هیچ آزمایشی به‌تنهایی بیش از %1σ ناسازگار نیست</translation>
    </message>
    <message>
        <source>“Export anyway (not a valid calibration)” on the export page writes it anyway, marked as not a valid calibration</source>
        <extracomment>the last advice: the expert's way out; no numbers</extracomment>
        <translation>گزینهٔ «با این حال صادر کن (کالیبراسیون معتبری نیست)» در صفحهٔ صدور آن را با این حال می‌نویسد، با نشانِ کالیبراسیون نامعتبر</translation>
    </message>
    <message>
        <source>the stated fixture precision, %1°, is below the %2° that the plain fit estimates from these rests (%3–%4°, 2σ, from %5 mounts): the stated precision is what is wrong, not the trials; refit with a fixture precision of %6°</source>
        <extracomment>%1: the fixture precision stated, degrees; %2: the plain fit's estimate, degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision to refit with, degrees</extracomment>
        <translation>دقت اعلام‌شدهٔ فیکسچر، %1°، کمتر از %2° است که برازش ساده از این حالت‌های سکون برآورد می‌کند (%3 تا %4°، ۲σ، از %5 نصب): نادرستی در دقت اعلام‌شده است، نه در آزمایش‌ها؛ با دقت فیکسچر %6° دوباره برازش کنید</translation>
    </message>
    <message>
        <source>the stated fixture precision, %1°, is above the %2° that the plain fit estimates from these rests (%3–%4°, 2σ, from %5 mounts): the stated precision is what is wrong, not the trials; refit with a fixture precision of %6°</source>
        <extracomment>%1: the fixture precision stated, degrees; %2: the plain fit's estimate, degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision to refit with, degrees</extracomment>
        <translation>دقت اعلام‌شدهٔ فیکسچر، %1°، بیشتر از %2° است که برازش ساده از این حالت‌های سکون برآورد می‌کند (%3 تا %4°، ۲σ، از %5 نصب): نادرستی در دقت اعلام‌شده است، نه در آزمایش‌ها؛ با دقت فیکسچر %6° دوباره برازش کنید</translation>
    </message>
    <message>
        <source>the precision target of %1 mg cannot be checked: %2</source>
        <extracomment>%1: the target U, mg; %2: why the uncertainty could not be stated (in English)</extracomment>
        <translation>هدف دقت %1 mg را نمی‌توان بررسی کرد: %2</translation>
    </message>
    <message>
        <source>precision target not reached: U (k = %1) = %2 mg, worst at 1 g (%3 axis), above the %4 mg asked for (Target U). To reach it: %L</source>
        <extracomment>%1: the coverage factor k; %2: the U reached, mg; %3: the axis (x, y or z); %4: the target, mg; %L: the ways to reach it, joined by "; "</extracomment>
        <translation>هدف دقت برآورده نشد: U (k = %1) = %2 mg، بدترین حالت در ۱ g (محور %3)، بیش از %4 mg خواسته‌شده (U هدف). برای رسیدن به آن: %L</translation>
    </message>
    <message>
        <source>about %1 mounts in all (now %2) of the kinds already made, as U falls with 1/√mounts</source>
        <extracomment>%1: the mounts needed; %2: the mounts made</extracomment>
        <translation>روی هم حدود %1 نصب (اکنون %2) از گونه‌هایی که تاکنون انجام شده، چون U با ۱/√(شمار نصب‌ها) کاهش می‌یابد</translation>
    </message>
    <message>
        <source>or, on the same trials, a fixture that places to %1° (now %2°: %3 % of u_c²)</source>
        <extracomment>%1: the fixture precision needed, degrees; %2: the fixture's now, degrees; %3: its share of u_c², %</extracomment>
        <translation>یا، با همین آزمایش‌ها، فیکسچری که تا %1° دقیق جای‌گذاری کند (اکنون %2°: %3 % از u_c²)</translation>
    </message>
    <message>
        <source>a better fixture alone cannot reach it (the fixture is %1 % of u_c²)</source>
        <extracomment>%1: the fixture's share of u_c², %</extracomment>
        <translation>یک فیکسچر بهتر به‌تنهایی به آن نمی‌رسد (سهم فیکسچر %1 % از u_c² است)</translation>
    </message>
    <message>
        <source>, </source>
        <extracomment>between the items of a list in a diagnosis (the trials or poses to redo)</extracomment>
        <translation>، </translation>
    </message>
    <message>
        <source>; </source>
        <extracomment>between the parts of a diagnosis (the reasons, the pieces of advice)</extracomment>
        <translation>؛ </translation>
    </message>
    <message>
        <source>the %1 model is not determined by these trials: %2 (%3)</source>
        <extracomment>why nothing can be exported. %1: the model&apos;s name (linear, quadratic, …); %2: the first combination the trials leave undetermined; %3: what to add for it</extracomment>
        <translation>مدل %1 با این آزمایش‌ها تعیین نمی‌شود: %2 (%3)</translation>
    </message>
    <message>
        <source>%1; but with the fixture precision given, %2°, more placements help only slowly (U falls with 1/√mounts): a fixture with hard stops (about 0.3°) helps more</source>
        <extracomment>%1: why the model is not determined (the sentence above); %2: the fixture precision given, degrees</extracomment>
        <translation>%1؛ اما با دقت فیکسچرِ داده‌شده، %2°، جای‌گذاری‌های بیشتر تنها به‌کندی کمک می‌کنند (U با ۱/√(شمار نصب‌ها) کاهش می‌یابد): فیکسچری با توقف‌گاه‌های سخت (حدود ۰٫۳°) بیشتر کمک می‌کند</translation>
    </message>
    <message>
        <source>only %1 usable trial(s) of %2: nothing can be determined</source>
        <extracomment>%1: the trials that could be used; %2: the trials in the session</extracomment>
        <translation>تنها %1 آزمایش از %2 آزمایش قابل استفاده است: هیچ چیز را نمی‌توان تعیین کرد</translation>
    </message>
    <message>
        <source>the %1 model is not determined: %2 combination(s) with 1σ above %3 m/s²</source>
        <extracomment>joint mode. %1: the model&apos;s name (linear, quadratic, …); %2: the parameter combinations left undetermined; %3: the tolerance, m/s²</extracomment>
        <translation>مدل %1 تعیین نمی‌شود: %2 ترکیب با ۱σ بیش از %3 m/s²</translation>
    </message>
    <message>
        <source>S·E2 + b: the “1 g sphere” combination of outputs %1</source>
        <extracomment>a parameter combination left undetermined; %1: the output axes (“x, y, z”)</extracomment>
        <translation>S·E2 + b: ترکیب «کرهٔ ۱ g» خروجی‌های %1</translation>
    </message>
    <message>
        <source>every static pose sits on the 1 g surface, where Ex²+Ey²+Ez² is nearly constant, so adding c·(Ex²+Ey²+Ez²) and subtracting c from b changes nothing there; rail slides (a few per cent of g, perpendicular to gravity) see it only faintly</source>
        <extracomment>why the 1 g sphere combination is undetermined; no numbers</extracomment>
        <translation>هر وضعیت ایستا روی سطح ۱ g قرار دارد، جایی که Ex²+Ey²+Ez² تقریباً ثابت است؛ پس افزودن c·(Ex²+Ey²+Ez²) و کم کردن c از b در آنجا چیزی را تغییر نمی‌دهد؛ لغزش‌های روی ریل (چند درصد g، عمود بر گرانش) آن را تنها به‌طور ضعیف می‌بینند</translation>
    </message>
    <message>
        <source>add data at other magnitudes: faster slides (≈0.3 g) or the table&apos;s rotation experiments</source>
        <extracomment>what to add for the 1 g sphere combination; no numbers</extracomment>
        <translation>داده‌هایی در اندازه‌های دیگر بیفزایید: لغزش‌های تندتر (≈۰٫۳ g) یا آزمایش‌های چرخشی میز</translation>
    </message>
    <message>
        <source>A (cross-product terms)</source>
        <extracomment>a parameter combination left undetermined: the matrix A; no numbers</extracomment>
        <translation>A (جمله‌های حاصل‌ضرب متقاطع)</translation>
    </message>
    <message>
        <source>no static pose has gravity shared between two fixture axes, so Ex·Ey, Ey·Ez and Ez·Ex never differ from zero enough to be told apart</source>
        <extracomment>why the cross-product terms are undetermined; no numbers</extracomment>
        <translation>در هیچ وضعیت ایستایی گرانش میان دو محور فیکسچر تقسیم نشده است، پس Ex·Ey، Ey·Ez و Ez·Ex هرگز آن‌قدر از صفر دور نمی‌شوند که بتوان آنها را از هم بازشناخت</translation>
    </message>
    <message>
        <source>add tilted poses on the 45° wedge (gravity split between two axes)</source>
        <extracomment>what to add for the cross-product terms; no numbers</extracomment>
        <translation>وضعیت‌های کج روی گوهٔ ۴۵° بیفزایید (گرانش میان دو محور تقسیم شود)</translation>
    </message>
    <message>
        <source>T and b (scale, misalignment and bias)</source>
        <extracomment>a parameter combination left undetermined: the matrix T and the bias b</extracomment>
        <translation>T و b (مقیاس، ناهم‌راستایی و بایاس)</translation>
    </message>
    <message>
        <source>gravity was seen along too few fixture directions to separate the scale of each axis from its bias</source>
        <extracomment>why scale and bias are undetermined; no numbers</extracomment>
        <translation>گرانش در شمار بسیار کمی از جهت‌های فیکسچر دیده شد و نمی‌توان مقیاس هر محور را از بایاس آن جدا کرد</translation>
    </message>
    <message>
        <source>add placements with other faces up (each of ±x, ±y, ±z once)</source>
        <extracomment>what to add for scale and bias; no numbers</extracomment>
        <translation>جای‌گذاری‌هایی با وجه‌های دیگر رو به بالا بیفزایید (هر یک از ‎±x، ‎±y و ‎±z یک بار)</translation>
    </message>
    <message>
        <source>S (quadratic terms)</source>
        <extracomment>a parameter combination left undetermined: the matrix S</extracomment>
        <translation>S (جمله‌های درجهٔ دوم)</translation>
    </message>
    <message>
        <source>the poses do not separate the squares Ex², Ey², Ez² from the linear terms</source>
        <extracomment>why the quadratic terms are undetermined; no numbers</extracomment>
        <translation>وضعیت‌ها مربع‌های Ex²، Ey² و Ez² را از جمله‌های خطی جدا نمی‌کنند</translation>
    </message>
    <message>
        <source>add the opposite faces (−x, −y, −z up) and wedge poses</source>
        <extracomment>what to add for the quadratic terms; no numbers</extracomment>
        <translation>وجه‌های مقابل (‎−x، ‎−y و ‎−z رو به بالا) و وضعیت‌های روی گوه را بیفزایید</translation>
    </message>
    <message>
        <source>a combination of the parameters</source>
        <extracomment>a parameter combination left undetermined, not one of the named ones</extracomment>
        <translation>ترکیبی از پارامترها</translation>
    </message>
    <message>
        <source>the trials do not constrain it</source>
        <extracomment>why that combination is undetermined; no numbers</extracomment>
        <translation>آزمایش‌ها آن را مقید نمی‌کنند</translation>
    </message>
    <message>
        <source>add more placements</source>
        <extracomment>what to add for it; no numbers</extracomment>
        <translation>جای‌گذاری‌های بیشتری بیفزایید</translation>
    </message>
    <message>
        <source>the orientation of the output frame (3 rotations)</source>
        <extracomment>joint mode: left undetermined without a fixture prior; no numbers</extracomment>
        <translation>جهت‌گیری چارچوب خروجی (۳ چرخش)</translation>
    </message>
    <message>
        <source>norm rows, displacement magnitudes and velocities are unchanged when the output frame is rotated</source>
        <extracomment>why the frame&apos;s orientation is undetermined; no numbers</extracomment>
        <translation>سطرهای نُرم، اندازهٔ جابه‌جایی‌ها و سرعت‌ها با چرخاندن چارچوب خروجی تغییر نمی‌کنند</translation>
    </message>
    <message>
        <source>state a fixture prior (orientation rows), or use the gravity-norm fit of the Static calibration tab, which fixes the frame by the upper-triangular convention</source>
        <extracomment>what to do about the frame&apos;s orientation; no numbers</extracomment>
        <translation>یک پیشین فیکسچر اعلام کنید (سطرهای جهت‌گیری)، یا از برازش نُرم گرانش در زبانهٔ کالیبراسیون ایستا استفاده کنید که چارچوب را با قرارداد بالامثلثی ثابت می‌کند</translation>
    </message>
    <message>
        <source>norm-preserving deformations of the quadratic terms</source>
        <extracomment>joint mode with norm rows only: left undetermined in the quadratic model</extracomment>
        <translation>تغییرشکل‌های نُرم‌نگه‌دارِ جمله‌های درجهٔ دوم</translation>
    </message>
    <message>
        <source>the quadratic model is not determined by gravity norms alone: every static pose lies on the 1 g surface, an ellipsoid Q(E) = 1 in raw output space, and Q(E) − 1 is itself a combination of the squared, cross-product, linear and constant regressors. Adding c·(Q(E) − 1) to any output axis leaves the output at every pose, and so every norm, unchanged while changing it arbitrarily away from 1 g (and rotations of the quadratic terms are invisible too), so such a fit is set by noise. Use the linear model, or add known-orientation rows and slide displacements (the calibration wizard) or data at other magnitudes</source>
        <extracomment>why gravity norms alone cannot determine the quadratic model; no numbers</extracomment>
        <translation>مدل درجه دو تنها با نُرم‌های گرانش تعیین نمی‌شود: هر وضعیت ایستا روی سطح ۱ g قرار دارد، یعنی بیضی‌گون Q(E) = ۱ در فضای خروجی خام، و Q(E) − ۱ خود ترکیبی از رگرسورهای مربعی، حاصل‌ضرب متقاطع، خطی و ثابت است. افزودن c·(Q(E) − ۱) به هر محور خروجی، خروجی را در هر وضعیت، و بنابراین هر نُرم را، بدون تغییر می‌گذارد، در حالی که آن را دور از ۱ g به‌دلخواه تغییر می‌دهد (چرخش‌های جمله‌های درجهٔ دوم نیز دیده نمی‌شوند)؛ پس چنین برازشی را نویز تعیین می‌کند. از مدل خطی استفاده کنید، یا سطرهای جهت‌گیری معلوم و جابه‌جایی‌های لغزش (راهنمای کالیبراسیون) یا داده‌هایی در اندازه‌های دیگر بیفزایید</translation>
    </message>
    <message>
        <source>use the linear model, or add orientation rows (a fixture prior) or slides</source>
        <extracomment>what to do about them; no numbers</extracomment>
        <translation>از مدل خطی استفاده کنید، یا سطرهای جهت‌گیری (یک پیشین فیکسچر) یا لغزش بیفزایید</translation>
    </message>
    <message>
        <source>the soak recording has no temperature (no temp_c column): record it from a sensor that reports its temperature</source>
        <extracomment>why the thermal fit is refused; no numbers</extracomment>
        <translation>ضبط دمایی دما ندارد (ستون temp_c ندارد): آن را از حسگری ضبط کنید که دمای خود را گزارش می‌کند</translation>
    </message>
    <message>
        <source>the order must be 1, 2 or 3 (or 0 to choose it), not %1</source>
        <extracomment>%1: the order of the drift polynomial asked for</extracomment>
        <translation>مرتبه باید ۱، ۲ یا ۳ باشد (یا ۰ برای انتخاب خودکار)، نه %1</translation>
    </message>
    <message>
        <source>the soak recording cannot be read as still stretches: %1</source>
        <extracomment>%1: why, as the static detection says it (in English)</extracomment>
        <translation>ضبط دمایی را نمی‌توان به بازه‌های بی‌حرکتی تقسیم کرد: %1</translation>
    </message>
    <message>
        <source>the soak holds only %1 still blocks of %2 s: record the sensor lying still for the whole warm-up (at least 10 minutes)</source>
        <extracomment>%1: the still blocks found; %2: a block&apos;s length, s</extracomment>
        <translation>ضبط دمایی تنها %1 بلوک بی‌حرکتیِ %2 ثانیه‌ای دارد: حسگر را در تمام مدت گرم شدن (دست‌کم ۱۰ دقیقه) بی‌حرکت ضبط کنید</translation>
    </message>
    <message>
        <source>the soak&apos;s temperature covers only %1 °C (%2–%3 °C); a drift of order %4 needs at least %5 °C, or its coefficients are set by noise and extrapolate wildly: let the sensor warm up from cold while it lies still (e.g. after 30 minutes in a refrigerator, or in a warm box), and record the whole warm-up</source>
        <extracomment>%1: the soak&apos;s temperature swing, °C; %2, %3: its lowest and highest temperature, °C; %4: the drift polynomial&apos;s order; %5: the swing that order needs, °C</extracomment>
        <translation>دمای ضبط دمایی تنها %1 °C را در بر می‌گیرد (%2 تا %3 °C)؛ رانش مرتبهٔ %4 دست‌کم %5 °C لازم دارد، وگرنه ضرایب آن را نویز تعیین می‌کند و برون‌یابی آن بی‌مهار می‌شود: بگذارید حسگر در حالی که بی‌حرکت است از سرما گرم شود (مثلاً پس از ۳۰ دقیقه در یخچال، یا در یک جعبهٔ گرم) و تمام مدت گرم شدن را ضبط کنید</translation>
    </message>
    <message>
        <source>the soak&apos;s temperature (%1–%2 °C) is outside %3…%4 °C, the widest operating range of the supported parts&apos; datasheets: a drift measured there does not describe the part in use; soak it within its operating range</source>
        <extracomment>%1, %2: the soak&apos;s lowest and highest temperature, °C; %3, %4: the widest operating range of the supported parts, °C</extracomment>
        <translation>دمای ضبط دمایی (%1 تا %2 °C) بیرون از %3…%4 °C است، یعنی گسترده‌ترین بازهٔ کاری در برگه‌های مشخصات قطعه‌های پشتیبانی‌شده: رانشی که آنجا اندازه‌گیری شود قطعهٔ در حال استفاده را توصیف نمی‌کند؛ ضبط دمایی را در بازهٔ کاری قطعه انجام دهید</translation>
    </message>
    <message>
        <source>the reference temperature %1 °C is outside the soak&apos;s %2–%3 °C (by more than %4 °C): the drift would be pinned to zero where it was not measured and extrapolated to the soak; record a soak that spans the temperature the base calibration was made at</source>
        <extracomment>%1: the reference temperature (the base calibration&apos;s), °C; %2, %3: the soak&apos;s lowest and highest temperature, °C; %4: the margin allowed, °C</extracomment>
        <translation>دمای مرجع %1 °C بیرون از بازهٔ %2 تا %3 °C ضبط دمایی است (بیش از %4 °C): رانش در جایی که اندازه‌گیری نشده صفر گرفته می‌شود و تا ضبط دمایی برون‌یابی می‌شود؛ ضبط دمایی‌ای انجام دهید که دمای کالیبراسیون پایه را در بر بگیرد</translation>
    </message>
    <message>
        <source>sensitivity drift on axis %1 needs poses in which that axis feels different gravity (its levels span %2 g over 1 pose): soak the sensor in at least two poses, e.g. with %1 up and %1 down, or fit the offset drift only</source>
        <extracomment>%1: the axis (x, y or z), three times; %2: how far its levels span, g</extracomment>
        <translation>رانش حساسیت محور %1 به وضعیت‌هایی نیاز دارد که آن محور در آنها گرانش متفاوتی حس کند (تراز آن در ۱ وضعیت تنها %2 g تغییر می‌کند): ضبط دمایی حسگر را دست‌کم در دو وضعیت انجام دهید، مثلاً با %1 رو به بالا و %1 رو به پایین، یا تنها رانش آفست را برازش کنید</translation>
    </message>
    <message>
        <source>sensitivity drift on axis %1 needs poses in which that axis feels different gravity (its levels span %2 g over %3 poses): soak the sensor in at least two poses, e.g. with %1 up and %1 down, or fit the offset drift only</source>
        <extracomment>%1: the axis (x, y or z), three times; %2: how far its levels span, g; %3: the poses</extracomment>
        <translation>رانش حساسیت محور %1 به وضعیت‌هایی نیاز دارد که آن محور در آنها گرانش متفاوتی حس کند (تراز آن در %3 وضعیت تنها %2 g تغییر می‌کند): ضبط دمایی حسگر را دست‌کم در دو وضعیت انجام دهید، مثلاً با %1 رو به بالا و %1 رو به پایین، یا تنها رانش آفست را برازش کنید</translation>
    </message>
    <message>
        <source>the cross-validation could not predict any held-out temperature range (each pose lies in one narrow range): soak in fewer, longer poses</source>
        <extracomment>why the thermal fit is refused; no numbers</extracomment>
        <translation>اعتبارسنجی متقابل هیچ بازهٔ دمایی کنارگذاشته‌ای را نتوانست پیش‌بینی کند (هر وضعیت در یک بازهٔ باریک قرار دارد): ضبط دمایی را در وضعیت‌های کمتر و طولانی‌تر انجام دهید</translation>
    </message>
    <message>
        <source>the soak does not determine the drift polynomial (rank-deficient)</source>
        <extracomment>why the thermal fit is refused; no numbers</extracomment>
        <translation>ضبط دمایی چندجمله‌ای رانش را تعیین نمی‌کند (ماتریس ناقص‌رتبه است)</translation>
    </message>
    <message>
        <source>%1 static poses, %2 distinct orientations (within %3° counts as one); the fit with %4 unknowns needs at least %5.</source>
        <extracomment>static poses. %1: the poses; %2: their distinct orientations; %3: the angle within which two count as one, degrees; %4: the model&apos;s unknowns; %5: the orientations it needs</extracomment>
        <translation>%1 وضعیت ایستا، %2 جهت‌گیری متمایز (جهت‌گیری‌هایی که کمتر از %3° با هم فاصله دارند یکی شمرده می‌شوند)؛ برازش با %4 مجهول دست‌کم %5 جهت‌گیری لازم دارد.</translation>
    </message>
    <message>
        <source>%1 All poses lie near one plane (rotations about sensor axis %2, or a cone about it): the scale, bias and misalignment of that axis are not determined. Add at least %3 poses with the sensor&apos;s %2 axis pointing up or down, or tilted 30° or more out of that plane.</source>
        <extracomment>%1: the sentence above (how many poses); %2: the sensor axis (X, Y or Z), twice; %3: the poses to add</extracomment>
        <translation>%1 همهٔ وضعیت‌ها نزدیک یک صفحه‌اند (چرخش حول محور %2 حسگر، یا مخروطی حول آن): مقیاس، بایاس و ناهم‌راستایی آن محور تعیین نمی‌شوند. دست‌کم %3 وضعیت بیفزایید که در آنها محور %2 حسگر رو به بالا یا پایین باشد، یا ۳۰° یا بیشتر از آن صفحه کج شده باشد.</translation>
    </message>
    <message>
        <source>%1 Add %2 more poses in new orientations (other faces up: +X, −X, +Y, −Y, +Z, −Z, and tilts of about 45° between them), each held still for a few seconds.</source>
        <extracomment>%1: the sentence above (how many poses); %2: the poses to add</extracomment>
        <translation>%1 %2 وضعیت دیگر در جهت‌گیری‌های تازه بیفزایید (وجه‌های دیگر رو به بالا: ‎+X، ‎−X، ‎+Y، ‎−Y، ‎+Z، ‎−Z، و کج‌شدگی‌هایی حدود ۴۵° میان آنها)، هر یک چند ثانیه بی‌حرکت.</translation>
    </message>
    <message>
        <source>the fit is not determined at its solution (relative singular value %1): %2</source>
        <extracomment>%1: the smallest singular value relative to the largest; %2: what the poses are (how many, what to add)</extracomment>
        <translation>برازش در جواب خود تعیین نمی‌شود (مقدار تکین نسبی %1): %2</translation>
    </message>
    <message>
        <source>gravity-norm fit: %1 pose σ for %2 poses</source>
        <extracomment>%1: the poses&apos; σ given; %2: the poses</extracomment>
        <translation>برازش نُرم گرانش: %1 مقدار σ برای %2 وضعیت</translation>
    </message>
    <message>
        <source>the gravity-norm fit did not converge in %1 iterations</source>
        <extracomment>%1: the iterations allowed</extracomment>
        <translation>برازش نُرم گرانش در %1 تکرار همگرا نشد</translation>
    </message>
    <message>
        <source>the gravity-norm fit did not converge</source>
        <extracomment>no numbers</extracomment>
        <translation>برازش نُرم گرانش همگرا نشد</translation>
    </message>
    <message>
        <source>the sensitivity of %1 (T_%1%1 × nominal / g = %2) is %3 % from the nominal %4 %5 per g (limit %6 %)</source>
        <extracomment>%1: the axis (x, y or z), three times; %2: its sensitivity relative to the nominal; %3: how far from it, %; %4: the nominal, raw units per g; %5: the raw units; %6: the limit, %</extracomment>
        <translation>حساسیت محور %1 (T_%1%1 × مقدار اسمی / g = %2) به اندازهٔ %3 % از مقدار اسمی %4 %5 بر g دور است (حد %6 %)</translation>
    </message>
    <message>
        <source>the sensitivity of %1 (T_%1%1 × nominal / g = %2) is %3 % from the poses&apos; own scale, about %4 %5 per g (limit %6 %)</source>
        <extracomment>%1: the axis (x, y or z), three times; %2: its sensitivity relative to the poses&apos; own scale; %3: how far from it, %; %4: the poses&apos; scale, raw units per g; %5: the raw units; %6: the limit, %</extracomment>
        <translation>حساسیت محور %1 (T_%1%1 × مقدار اسمی / g = %2) به اندازهٔ %3 % از مقیاس خود وضعیت‌ها، حدود %4 %5 بر g، دور است (حد %6 %)</translation>
    </message>
    <message>
        <source>pose %1 disagrees with the others: fitted without it, the others agree to %2 m/s² (1σ) but predict its norm %3 m/s² off (%4 times that, limit %5 times and %6 % of g); redo that pose, held still, and check that the sensor was not touched during it</source>
        <extracomment>%1: the pose (0-based, as in the table); %2: how well the others agree, 1σ, m/s²; %3: how far they predict its norm off, m/s² (signed); %4: that in their σ; %5: the limit, in σ; %6: the floor, % of g</extracomment>
        <translation>وضعیت %1 با دیگر وضعیت‌ها ناسازگار است: در برازشِ بدون آن، دیگر وضعیت‌ها تا %2 m/s² (۱σ) با هم سازگارند اما نُرم آن را %3 m/s² دورتر پیش‌بینی می‌کنند (%4 برابر آن، با حد %5 برابر و %6 % از g)؛ آن وضعیت را بی‌حرکت دوباره انجام دهید و بررسی کنید که حسگر در آن هنگام لمس نشده باشد</translation>
    </message>
    <message>
        <source>the gravity-norm residual RMS %1 m/s² is %2 % of g (limit %3 %): the poses do not agree on one calibration; largest residuals: %L; redo those poses, held still, and check the recording</source>
        <extracomment>%1: the residual RMS, m/s²; %2: that in % of g; %3: the limit, % of g; %L: the poses with the largest residuals, each “pose N (r m/s²)”</extracomment>
        <translation>RMS باقی‌ماندهٔ نُرم گرانش %1 m/s² است، یعنی %2 % از g (حد %3 %): وضعیت‌ها بر سر یک کالیبراسیون هم‌داستان نیستند؛ بزرگ‌ترین باقی‌مانده‌ها: %L؛ آن وضعیت‌ها را بی‌حرکت دوباره انجام دهید و ضبط را بررسی کنید</translation>
    </message>
    <message>
        <source>pose %1 (%2 m/s²)</source>
        <extracomment>%1: the pose (0-based, as in the table); %2: its residual, m/s² (signed)</extracomment>
        <translation>وضعیت %1 (%2 m/s²)</translation>
    </message>
    <message>
        <source>%1 %2; until then the model selection cannot compare the %3 model with the simpler ones and uses the best one it can cross-validate.</source>
        <extracomment>%1: why the model cannot be cross-validated; %2: what to add; %3: the model&apos;s name (bias, scale-bias, linear)</extracomment>
        <translation>%1 %2؛ تا آن زمان انتخاب مدل نمی‌تواند مدل %3 را با مدل‌های ساده‌تر مقایسه کند و بهترین مدلی را به کار می‌برد که می‌تواند اعتبارسنجی متقابل کند.</translation>
    </message>
    <message>
        <source>The %1 model (%2 unknowns) fits these %3 poses in %4 distinct orientations but cannot be cross-validated: each leave-one-out fit keeps %5 poses and needs %6 distinct orientations, so the poses need %7.</source>
        <extracomment>%1: the model&apos;s name; %2: its unknowns; %3: the poses; %4: their distinct orientations; %5: the poses each leave-one-out fit keeps; %6: the orientations it needs; %7: the orientations the poses need</extracomment>
        <translation>مدل %1 (%2 مجهول) بر این %3 وضعیت در %4 جهت‌گیری متمایز برازش می‌شود اما نمی‌توان آن را اعتبارسنجی متقابل کرد: هر برازشِ یکی‌کنارگذار %5 وضعیت را نگه می‌دارد و %6 جهت‌گیری متمایز لازم دارد، پس وضعیت‌ها به %7 جهت‌گیری نیاز دارند.</translation>
    </message>
    <message>
        <source>The %1 model (%2 unknowns) needs %3 distinct orientations to be fitted and %4 to be cross-validated; these %5 poses have %6.</source>
        <extracomment>%1: the model&apos;s name; %2: its unknowns; %3: the orientations a fit needs; %4: the orientations cross-validation needs; %5: the poses; %6: their distinct orientations</extracomment>
        <translation>مدل %1 (%2 مجهول) برای برازش %3 جهت‌گیری متمایز و برای اعتبارسنجی متقابل %4 جهت‌گیری لازم دارد؛ این %5 وضعیت %6 جهت‌گیری دارند.</translation>
    </message>
    <message>
        <source>All poses lie near one plane (rotations about sensor axis %1): add %2 more poses with the sensor&apos;s %1 axis pointing up or down, or tilted 30° or more out of that plane</source>
        <extracomment>%1: the sensor axis (X, Y or Z), twice; %2: the poses to add</extracomment>
        <translation>همهٔ وضعیت‌ها نزدیک یک صفحه‌اند (چرخش حول محور %1 حسگر): %2 وضعیت دیگر بیفزایید که در آنها محور %1 حسگر رو به بالا یا پایین باشد، یا ۳۰° یا بیشتر از آن صفحه کج شده باشد</translation>
    </message>
    <message>
        <source>Add %1 more pose with a new orientation (other faces up: +X, −X, +Y, −Y, +Z, −Z, or tilts of about 45° between them), each held still for a few seconds</source>
        <extracomment>%1: the poses to add (1)</extracomment>
        <translation>%1 وضعیت دیگر با جهت‌گیری تازه بیفزایید (وجه‌های دیگر رو به بالا: ‎+X، ‎−X، ‎+Y، ‎−Y، ‎+Z، ‎−Z، یا کج‌شدگی‌هایی حدود ۴۵° میان آنها)، هر یک چند ثانیه بی‌حرکت</translation>
    </message>
    <message>
        <source>Add %1 more poses with new orientations (other faces up: +X, −X, +Y, −Y, +Z, −Z, or tilts of about 45° between them), each held still for a few seconds</source>
        <extracomment>%1: the poses to add</extracomment>
        <translation>%1 وضعیت دیگر با جهت‌گیری‌های تازه بیفزایید (وجه‌های دیگر رو به بالا: ‎+X، ‎−X، ‎+Y، ‎−Y، ‎+Z، ‎−Z، یا کج‌شدگی‌هایی حدود ۴۵° میان آنها)، هر یک چند ثانیه بی‌حرکت</translation>
    </message>
    <message>
        <source>%1 model not determined: %2 parameter combination(s) with 1σ above %3 m/s²</source>
        <extracomment>how the fit chose its model. %1: the model's name (linear, quadratic, …); %2: the parameter combinations left undetermined; %3: the tolerance, m/s²</extracomment>
        <translation>مدل %1 تعیین نشد: %2 ترکیب از پارامترها با ۱σ بیش از %3 m/s²</translation>
    </message>
    <message>
        <source>the '1 g sphere' combination of S and b is pinned by convention: the isotropic part of S is zero (trace of S = 0 in normalised units); outputs away from 1 g carry that convention</source>
        <extracomment>how the fit chose its model; no numbers</extracomment>
        <translation>ترکیب «کرهٔ ۱ g» از S و b بنا به قرارداد ثابت شده است: بخش همسانگرد S صفر است (ردّ S در یکاهای بهنجارشده برابر ۰ است)؛ خروجی‌های دور از ۱ g این قرارداد را با خود دارند</translation>
    </message>
    <message>
        <source>stopped at the linear model: the quadratic terms are not determined</source>
        <extracomment>how the fit chose its model; no numbers</extracomment>
        <translation>برازش در مدل خطی ایستاد: جمله‌های درجه دو تعیین نمی‌شوند</translation>
    </message>
    <message>
        <source>%1 mounts for %2 trials, as the session states: the trials of a mount share its placement error</source>
        <extracomment>%1: the mounts; %2: the trials used</extracomment>
        <translation>%1 نصب برای %2 آزمایش، همان‌گونه که نشست بیان می‌کند: آزمایش‌های یک نصب خطای جای‌گذاری آن را با هم شریک‌اند</translation>
    </message>
    <message>
        <source>%1 mounts for %2 trials, inferred from the recording (the session states none): consecutive trials in the same placement with no handling between them share one placement error; state `mount` per trial in the session to override</source>
        <extracomment>%1: the mounts; %2: the trials used</extracomment>
        <translation>%1 نصب برای %2 آزمایش، برگرفته از ضبط (نشست هیچ نصبی بیان نمی‌کند): آزمایش‌های پیاپی در یک جای‌گذاری که میانشان دست به حسگر زده نشده یک خطای جای‌گذاری مشترک دارند؛ برای تغییر آن، نصبِ هر آزمایش را در نشست بیان کنید</translation>
    </message>
    <message>
        <source>noise from the Allan noise model (white-noise density and bias instability), not from each rest's own sample variance</source>
        <extracomment>where the fit's noise comes from; no numbers</extracomment>
        <translation>نویز از مدل نویز آلن (چگالی نویز سفید و ناپایداری بایاس) گرفته شده است، نه از واریانس نمونه‌های خودِ هر حالت سکون</translation>
    </message>
    <message>
        <source>residuals are %1× larger than the noise model predicts (χ²/dof = %2): uncertainties scaled by √(χ²/dof)</source>
        <extracomment>%1: √(χ²/dof), how many times larger; %2: χ²/dof</extracomment>
        <translation>باقی‌مانده‌ها %1 برابر بزرگ‌تر از پیش‌بینی مدل نویزند (χ²/dof = %2): عدم‌قطعیت‌ها در √(χ²/dof) ضرب شدند</translation>
    </message>
    <message>
        <source>the linear model leaves about %1 m/s² of model error: combinations resolved better than that are fitted</source>
        <extracomment>%1: the linear model's model error, m/s²</extracomment>
        <translation>مدل خطی حدود %1 m/s² خطای مدل به جا می‌گذارد: ترکیب‌هایی که بهتر از این تفکیک می‌شوند برازش شدند</translation>
    </message>
    <message>
        <source>the static poses disagree with the model by %1 m/s² (1σ) beyond their noise: weighted accordingly</source>
        <extracomment>%1: the static model error σ_m, m/s²</extracomment>
        <translation>وضعیت‌های ایستا فراتر از نویز خود به اندازهٔ %1 m/s² (۱σ) با مدل ناسازگارند: وزن‌دهی بر همین پایه انجام شد</translation>
    </message>
    <message>
        <source>the fit did NOT converge in %1 iterations</source>
        <extracomment>%1: the iterations made</extracomment>
        <translation>برازش در %1 تکرار همگرا نشد</translation>
    </message>
    <message>
        <source>the fixture places the sensor to %1° (1σ), beyond the %2° up to which the stated uncertainty was checked on simulated sessions: a fixture with hard stops (a face pressed against a bracket places to about 0.3°) makes the calibration more precise</source>
        <extracomment>%1: the fixture precision stated, degrees; %2: the precision up to which U was checked, degrees</extracomment>
        <translation>فیکسچر حسگر را با دقت %1° (۱σ) جای می‌گذارد، فراتر از %2° که عدم‌قطعیت بیان‌شده تا آنجا روی نشست‌های شبیه‌سازی‌شده بررسی شده است: فیکسچری با تکیه‌گاه سخت (وجهی که به یک براکت فشرده شود، حدود ۰٫۳° دقت دارد) کالیبراسیون را دقیق‌تر می‌کند</translation>
    </message>
    <message>
        <source>the fixture places the sensor to %1° (1σ, estimated from the rests), beyond the %2° up to which the stated uncertainty was checked on simulated sessions: a fixture with hard stops (a face pressed against a bracket places to about 0.3°) makes the calibration more precise</source>
        <extracomment>%1: the fixture precision estimated from the rests, degrees; %2: the precision up to which U was checked, degrees</extracomment>
        <translation>فیکسچر حسگر را با دقت %1° (۱σ، برآوردشده از حالت‌های سکون) جای می‌گذارد، فراتر از %2° که عدم‌قطعیت بیان‌شده تا آنجا روی نشست‌های شبیه‌سازی‌شده بررسی شده است: فیکسچری با تکیه‌گاه سخت (وجهی که به یک براکت فشرده شود، حدود ۰٫۳° دقت دارد) کالیبراسیون را دقیق‌تر می‌کند</translation>
    </message>
    <message>
        <source>the static rows' residuals across gravity imply a fixture precision of about %1°, the stated prior is %2°: check the setting</source>
        <extracomment>joint mode. %1: the fixture precision the residuals imply, degrees; %2: the stated prior, degrees</extracomment>
        <translation>باقی‌مانده‌های سطرهای ایستا در راستای عمود بر گرانش دقت فیکسچری حدود %1° را نشان می‌دهند، در حالی که پیشین بیان‌شده %2° است: این تنظیم را بررسی کنید</translation>
    </message>
    <message>
        <source>joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a stated fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 m/s²; Gauss–Newton converged after %8 iteration(s)</source>
        <extracomment>joint mode. %1: the norm rows; %2: the trials' rests; %3: the extra poses; %4: the orientation rows; %5: the fixture prior, degrees; %6: the slide rows; %7: the gravity-norm residual RMS, m/s²; %8: the Gauss–Newton iterations</extracomment>
        <translation>حالت توأم: %1 سطر نُرم (%2 حالت سکون + %3 وضعیت)، %4 سطر جهت‌گیری با پیشین فیکسچر بیان‌شدهٔ %5°، %6 سطر لغزش؛ rms باقی‌ماندهٔ نُرم گرانش %7 m/s²؛ گاوس–نیوتن پس از %8 تکرار همگرا شد</translation>
    </message>
    <message>
        <source>joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a stated fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 m/s²; Gauss–Newton did NOT converge after %8 iteration(s)</source>
        <extracomment>joint mode. %1: the norm rows; %2: the trials' rests; %3: the extra poses; %4: the orientation rows; %5: the fixture prior, degrees; %6: the slide rows; %7: the gravity-norm residual RMS, m/s²; %8: the Gauss–Newton iterations</extracomment>
        <translation>حالت توأم: %1 سطر نُرم (%2 حالت سکون + %3 وضعیت)، %4 سطر جهت‌گیری با پیشین فیکسچر بیان‌شدهٔ %5°، %6 سطر لغزش؛ rms باقی‌ماندهٔ نُرم گرانش %7 m/s²؛ گاوس–نیوتن پس از %8 تکرار همگرا نشد</translation>
    </message>
    <message>
        <source>Gauss–Newton did NOT converge: the last iterate is not a calibration</source>
        <extracomment>joint mode; no numbers</extracomment>
        <translation>گاوس–نیوتن همگرا نشد: آخرین تکرار یک کالیبراسیون نیست</translation>
    </message>
    <message>
        <source>the result depends weakly on the fixture prior: scaling it by 0.25 to 4 moves the calibrated output by at most %1 m/s² on the 1 g sphere and no parameter by more than %2 σ (%3)%4</source>
        <extracomment>joint mode. %1: the largest change of the output on the 1 g sphere, m/s²; %2: the largest change of a parameter, in its σ; %3: that parameter's name; %4: what the fit without orientation rows gives (starts with "; "), or nothing</extracomment>
        <translation>نتیجه اندکی به پیشین فیکسچر وابسته است: ضرب آن در ۰٫۲۵ تا ۴ خروجی کالیبره‌شده را روی کرهٔ ۱ g حداکثر %1 m/s² جابه‌جا می‌کند و هیچ پارامتری را بیش از %2 σ (%3)%4</translation>
    </message>
    <message>
        <source>the result depends strongly on the fixture prior: scaling it by 0.25 to 4 moves the calibrated output by at most %1 m/s² on the 1 g sphere and no parameter by more than %2 σ (%3)%4 — the prior is probably mis-stated: measure the fixture's precision, or trust the fit only where the norm rows and slides determine it</source>
        <extracomment>joint mode. %1: the largest change of the output on the 1 g sphere, m/s²; %2: the largest change of a parameter, in its σ; %3: that parameter's name; %4: what the fit without orientation rows gives (starts with "; "), or nothing</extracomment>
        <translation>نتیجه به‌شدت به پیشین فیکسچر وابسته است: ضرب آن در ۰٫۲۵ تا ۴ خروجی کالیبره‌شده را روی کرهٔ ۱ g حداکثر %1 m/s² جابه‌جا می‌کند و هیچ پارامتری را بیش از %2 σ (%3)%4 — پیشین احتمالاً نادرست بیان شده است: دقت فیکسچر را اندازه بگیرید، یا به برازش تنها در جایی اعتماد کنید که سطرهای نُرم و لغزش‌ها آن را تعیین می‌کنند</translation>
    </message>
    <message>
        <source>; without orientation rows: %1 m/s², %2 σ</source>
        <extracomment>ends the sentence above. %1: the change of the output without orientation rows, m/s²; %2: the largest change of a parameter, in its σ</extracomment>
        <translation>؛ بدون سطرهای جهت‌گیری: %1 m/s²، %2 σ</translation>
    </message>
    <message>
        <source>; without orientation rows the fit is not determined</source>
        <extracomment>ends the sentence above; no numbers</extracomment>
        <translation>؛ بدون سطرهای جهت‌گیری برازش تعیین نمی‌شود</translation>
    </message>
    <message>
        <source>the fit is not determined</source>
        <extracomment>why no expanded uncertainty can be stated; no numbers</extracomment>
        <translation>برازش تعیین نشده است</translation>
    </message>
    <message>
        <source>the fit is not determined: %1</source>
        <extracomment>why no expanded uncertainty can be stated. %1: why the fit is not determined</extracomment>
        <translation>برازش تعیین نشده است: %1</translation>
    </message>
    <message>
        <source>the fit's parameters or their covariance are not finite</source>
        <extracomment>why no expanded uncertainty can be stated; no numbers</extracomment>
        <translation>پارامترهای برازش یا کوواریانس آنها متناهی نیستند</translation>
    </message>
    <message>
        <source>a combination of the %1 model's parameters is not seen by the data at all (its information is zero): its uncertainty is unbounded</source>
        <extracomment>why no expanded uncertainty can be stated. %1: the model's name (linear, quadratic, …)</extracomment>
        <translation>داده‌ها ترکیبی از پارامترهای مدل %1 را اصلاً نمی‌بینند (اطلاعات آن صفر است): عدم‌قطعیت آن بی‌کران است</translation>
    </message>
    <message>
        <source>order %1: cross-validated RMS %2 mg</source>
        <extracomment>%1: the drift polynomial's order; %2: its cross-validated RMS, mg</extracomment>
        <translation>مرتبهٔ %1: RMS اعتبارسنجی متقابل %2 mg</translation>
    </message>
    <message>
        <source>order %1: cross-validated RMS %2 mg (chosen)</source>
        <extracomment>%1: the drift polynomial's order (the one chosen); %2: its cross-validated RMS, mg</extracomment>
        <translation>مرتبهٔ %1: RMS اعتبارسنجی متقابل %2 mg (برگزیده)</translation>
    </message>
    <message>
        <source>%1 still stretch(es) shorter than two blocks were left out</source>
        <extracomment>%1: the still stretches left out</extracomment>
        <translation>%1 بازهٔ بی‌حرکتی کوتاه‌تر از دو بلوک کنار گذاشته شد</translation>
    </message>
    <message>
        <source>reference temperature %1 °C: the mean of the base calibration's rests, where it holds</source>
        <extracomment>%1: the reference temperature, °C</extracomment>
        <translation>دمای مرجع %1 °C: میانگین حالت‌های سکون کالیبراسیون پایه، جایی که آن کالیبراسیون برقرار است</translation>
    </message>
    <message>
        <source>the base calibration does not record its temperature: the reference is the soak's mean temperature, so the compensation is right only if the calibration was made there</source>
        <extracomment>where the reference temperature comes from; no numbers</extracomment>
        <translation>کالیبراسیون پایه دمای خود را ثبت نکرده است: مرجع، دمای میانگین ضبط دمایی است، پس جبران‌سازی تنها در صورتی درست است که کالیبراسیون در همان دما انجام شده باشد</translation>
    </message>
    <message>
        <source>the fitted model cannot be inverted at 1 g along (%1, %2, %3): its calibrated output does not reach there</source>
        <extracomment>why no expanded uncertainty can be stated. %1, %2, %3: the direction's x, y and z components, g</extracomment>
        <translation>مدل برازش‌شده را نمی‌توان در ۱ g در راستای (%1، %2، %3) وارون کرد: خروجی کالیبره‌شدهٔ آن به آنجا نمی‌رسد</translation>
    </message>
    <message>
        <source>the fitted model cannot be inverted at %1 g, within the session's range</source>
        <extracomment>why no expanded uncertainty can be stated. %1: the magnitude, g</extracomment>
        <translation>مدل برازش‌شده را نمی‌توان در %1 g، درون بازهٔ نشست، وارون کرد</translation>
    </message>
</context>
<context>
    <name>RefusalText</name>
    <message>
        <source>. </source>
        <extracomment>between the reasons and a precision target not reached</extracomment>
        <translation>. </translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>چرا: %L1</translation>
    </message>
    <message>
        <source>Why: %1.</source>
        <translation>چرا: %L1.</translation>
    </message>
    <message>
        <source>What to do: %1.</source>
        <translation>چه باید کرد: %L1.</translation>
    </message>
</context>
<context>
    <name>DiagnosisWord</name>
    <message>
        <source>samples file</source>
        <extracomment>the kind of file expected (“… is a folder, not a samples file”)</extracomment>
        <translation>پروندهٔ نمونه‌ها</translation>
    </message>
    <message>
        <source>JSON file</source>
        <extracomment>the kind of file expected (“… is a folder, not a JSON file”)</extracomment>
        <translation>پروندهٔ جی‌سان</translation>
    </message>
    <message>
        <source>calibration file</source>
        <extracomment>the kind of file expected: a calibration kept in the history</extracomment>
        <translation>پروندهٔ کالیبراسیون</translation>
    </message>
    <message>
        <source>calibration index</source>
        <extracomment>the kind of file expected: the calibration history's index</extracomment>
        <translation>فهرست کالیبراسیون‌ها</translation>
    </message>
    <message>
        <source>linear</source>
        <extracomment>a model&apos;s name in a diagnosis (“the linear model is not determined …”)</extracomment>
        <translation>خطی</translation>
    </message>
    <message>
        <source>quadratic</source>
        <extracomment>a model&apos;s name in a diagnosis (“the quadratic model is not determined …”)</extracomment>
        <translation>درجه دو</translation>
    </message>
    <message>
        <source>quadratic (1 g sphere pinned)</source>
        <extracomment>a model&apos;s name: quadratic, with the isotropic part of S set to zero by convention</extracomment>
        <translation>درجه دو (کرهٔ ۱ g ثابت‌شده)</translation>
    </message>
    <message>
        <source>bias</source>
        <extracomment>a gravity-norm model&apos;s name: one common scale and three biases</extracomment>
        <translation>بایاس</translation>
    </message>
    <message>
        <source>scale-bias</source>
        <extracomment>a gravity-norm model&apos;s name: a scale and a bias per axis</extracomment>
        <translation>مقیاس و بایاس</translation>
    </message>
    <message>
        <source>counts</source>
        <extracomment>the raw output&apos;s units (“16384 counts per g”)</extracomment>
        <translation>شمارش</translation>
    </message>
</context>
</TS>
