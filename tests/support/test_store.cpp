// Compiled into every test executable (tests/CMakeLists.txt): what a test exports is kept in a
// calibration history under the build tree, never in the user's data folder
// (ACCELCAL_STORE, adapters/usecase/calibration_history.h), for the test and every accelcal it
// runs. A case that looks at the store uses a folder of its own (--store, or ACCELCAL_STORE set
// again).
#include <cstdlib>

namespace test_store {

struct StoreUnderTheBuildTree
{
    StoreUnderTheBuildTree()
    {
        ::setenv("ACCELCAL_STORE", ACCELCAL_TEST_TMP "/calibration-store", 1);
    }
};

const StoreUnderTheBuildTree kStoreUnderTheBuildTree;

} // namespace test_store
