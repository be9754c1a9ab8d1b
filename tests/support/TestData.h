#ifndef FLEET_TESTS_SUPPORT_TESTDATA_
#define FLEET_TESTS_SUPPORT_TESTDATA_

#include <string>

namespace fleet
{
    namespace test
    {
        /** \brief Absolute path of a file in the repository, e.g. sourcePath("data/default.yaml"). */
        std::string sourcePath(const std::string &relative);
        /** \brief Absolute path of a file under the shared folder beside the checkout (FLEET_SHARED_DIR
            overrides), e.g. sharedPath("benchmarks/movingai/maps/empty-8-8.map"). */
        std::string sharedPath(const std::string &relative);
        /** \brief A fresh, empty temporary directory for one test. */
        std::string tempDir(const std::string &tag);
        /** \brief Writes \e text to \e path (creating or truncating it); returns \e path. */
        std::string writeFile(const std::string &path, const std::string &text);
    }  // namespace test
}  // namespace fleet

#endif
