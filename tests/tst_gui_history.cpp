// The wizard's export page keeps the exported file in the sensor's calibration history, as
// `accelcal fit -o` does, and says so in its status text; `accelcal history` then lists it.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/store_environment.h"
#include "support/wizard_rig.h"

#include "adapters/usecase/calibration_history.h"
#include "ui/i18n/language.h"
#include "ui/wizard/export_page.h"

#include <QCheckBox>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_history {

using namespace accelcal;
using namespace accelcal::ui;

TEST(GuiHistory, TheExportPageKeepsTheFileInTheCalibrationHistoryAndSaysSo)
{
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
    QTemporaryDir store;
    ASSERT_TRUE(store.isValid());
    const test::StoreEnvironment env(store.path());
    const QString dir = QString::fromStdString(test::scratchDir());
    guitest::WizardRig rig(dir, QStringLiteral("GUI-HIST-1"), QStringLiteral("faces"));
    ASSERT_TRUE(rig.recordAllAndFit());
    ASSERT_TRUE(rig.wiz->context().fit->determined) << rig.wiz->context().fit->refusal;
    ASSERT_TRUE(rig.next(CalibrationWizard::Export));
    ExportPage *page = rig.wiz->exportPage();
    // Six faces may not make a valid calibration: then it is exported marked, and kept too.
    if (!rig.wiz->context().fit->exportable())
        page->forceBox()->setChecked(true);
    QString error;
    ASSERT_TRUE(page->exportNow(error)) << error.toStdString();
    const QString status = page->status()->text();
    const std::optional<CalibrationHistory> h =
        readCalibrationHistory(store.path(), QStringLiteral("GUI-HIST-1"));
    ASSERT_TRUE(h.has_value()) << status.toStdString();
    ASSERT_EQ(h->entries.size(), 1u);
    EXPECT_TRUE(status.contains(QStringLiteral("Kept in the calibration history of GUI-HIST-1 "
                                               "(calibrations kept: 1): ") +
                                h->path(h->entries[0])))
        << status.toStdString();
    EXPECT_EQ(h->entries[0].source, page->path()->text());
    EXPECT_EQ(h->entries[0].forced, !rig.wiz->context().fit->exportable());
    // The copy is the exported file, byte for byte; the command line lists it.
    QFile exported(page->path()->text()), kept(h->path(h->entries[0]));
    ASSERT_TRUE(exported.open(QIODevice::ReadOnly) && kept.open(QIODevice::ReadOnly));
    EXPECT_EQ(exported.readAll(), kept.readAll());
    const test::CliResult r =
        test::runCli({"history", "GUI-HIST-1", "--store", store.path().toStdString()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(h->entries[0].file.toStdString()), std::string::npos) << r.out;
}

} // namespace tst_gui_history
