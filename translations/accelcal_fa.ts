<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fa" sourcelanguage="en">
<context>
    <name>Certificate</name>
    <message>
        <source>%1 up, %2 along the rail</source>
        <translation>%1 رو به بالا، %2 در امتداد ریل</translation>
    </message>
    <message>
        <source>up %1, along %2</source>
        <translation>بالا %1، امتداد %2</translation>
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
        <translation>%1 %2 بر g</translation>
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
        <source>Certificate issued</source>
        <translation>تاریخ صدور گواهی</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>نرم‌افزار</translation>
    </message>
    <message>
        <source>%1 (coefficients made by %2)</source>
        <translation>%1 (ضرایب ساختهٔ %2)</translation>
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
        <source>Environment</source>
        <translation>شرایط محیطی</translation>
    </message>
    <message>
        <source>Local gravity</source>
        <translation>گرانش محلی</translation>
    </message>
    <message>
        <source>%1 m/s²</source>
        <translation>%1 m/s²</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>دما</translation>
    </message>
    <message>
        <source>%1 °C</source>
        <translation>%1 °C</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>روش</translation>
    </message>
    <message>
        <source>The sensor was mounted in a fixture in the placements listed below. Static trials observe gravity; slides along the rail between two rests, measured with a caliper, observe the scale along the rail through the double integral of the acceleration. The model f = T·E + A·E12 + S·E2 + b (E raw output, E12 = [ExEy, EyEz, EzEx], E2 = [Ex², Ey², Ez²], f specific force in m/s², fixture frame) is fitted by weighted least squares; uncertainties are 1σ from the covariance.</source>
        <translation>حسگر در یک نگهدارنده و در وضعیت‌های فهرست‌شدهٔ زیر نصب شد. آزمون‌های ایستا گرانش را مشاهده می‌کنند؛ لغزش‌ها در امتداد ریل میان دو حالت سکون، که با کولیس اندازه‌گیری شده‌اند، ضریب مقیاس در امتداد ریل را از راه انتگرال دوگانهٔ شتاب مشاهده می‌کنند. مدل f = T·E + A·E12 + S·E2 + b (E خروجی خام، E12 = [ExEy, EyEz, EzEx]، E2 = [Ex², Ey², Ez²]، f نیروی ویژه بر حسب m/s² در چارچوب نگهدارنده) با کمترین مربعات وزن‌دار برازش شده است؛ عدم‌قطعیت‌ها ۱σ و برگرفته از ماتریس کوواریانس‌اند.</translation>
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
        <translation>%1 از %2</translation>
    </message>
    <message>
        <source>Condition number</source>
        <translation>عدد حالت</translation>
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
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>χ²/dof</source>
        <translation>χ² بر درجهٔ آزادی</translation>
    </message>
    <message>
        <source>%1 (%2 degrees of freedom)</source>
        <translation>%1 (%2 درجهٔ آزادی)</translation>
    </message>
    <message>
        <source>Fixture precision</source>
        <translation>دقت نگهدارنده</translation>
    </message>
    <message>
        <source>%1° (%2)</source>
        <translation>%1° (%2)</translation>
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
        <source>Note: refitting this session does not determine the model (%1); the residuals below are of that attempt.</source>
        <translation>توجه: برازش دوبارهٔ این نشست مدل را تعیین نمی‌کند (%1)؛ باقی‌مانده‌های زیر مربوط به همان تلاش‌اند.</translation>
    </message>
    <message>
        <source>Note: the coefficients differ from a refit of this session by up to %1σ (they were made with other options or data); the residuals below are of the refit.</source>
        <translation>توجه: ضرایب تا %1σ با برازش دوبارهٔ این نشست تفاوت دارند (با گزینه‌ها یا داده‌های دیگری ساخته شده‌اند)؛ باقی‌مانده‌های زیر مربوط به برازش دوباره‌اند.</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>آزمون‌ها</translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation>برازش نشده</translation>
    </message>
    <message>
        <source>flagged: over %1σ</source>
        <translation>علامت‌خورده: بیش از %1σ</translation>
    </message>
    <message>
        <source>used</source>
        <translation>به‌کاررفته</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>ردشده: %1</translation>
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
        <translation>%1 – %2</translation>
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
        <translation>%1 ± %2</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>خروجی</translation>
    </message>
    <message>
        <source>Coefficients (raw units → m/s², fixture frame), ± 1σ</source>
        <translation>ضرایب (یکای خام ← m/s²، چارچوب نگهدارنده)، ± ۱σ</translation>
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
        <translation>توجه: %1</translation>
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
        <translation>مرجع %1: %2 نمونه از %3 s تا %4 s.</translation>
    </message>
    <message>
        <source> MLP model: %1.</source>
        <translation> مدل MLP: %1.</translation>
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
        <translation>گواهی کالیبراسیون %1</translation>
    </message>
    <message>
        <source>AccelCal calibration certificate · sensor %1 · page %2</source>
        <translation>گواهی کالیبراسیون AccelCal · حسگر %1 · صفحهٔ %2</translation>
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
</context>
<context>
    <name>ChartText</name>
    <message>
        <source>Residual per trial: no trial was used</source>
        <translation>باقی‌مانده برای هر آزمون: هیچ آزمونی به کار نرفت</translation>
    </message>
    <message>
        <source>Normalised residual per trial (%1σ flags a trial)</source>
        <translation>باقی‌ماندهٔ بهنجار هر آزمون (%1σ آزمون را علامت می‌زند)</translation>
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
        <translation>اجرای راستی‌آزمایی، محور %1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>زمان (s)</translation>
    </message>
    <message>
        <source>f%1 (m/s²)</source>
        <translation>f%1 (m/s²)</translation>
    </message>
    <message>
        <source>trials %1 to %2, in the order of the trial table</source>
        <translation>آزمون‌های %1 تا %2، به ترتیب جدول آزمون‌ها</translation>
    </message>
</context>
</TS>
