#include "tests/support/TestData.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace fleet
{
    namespace test
    {
        std::string sourcePath(const std::string &relative)
        {
            return std::string(FLEET_SOURCE_DIR) + "/" + relative;
        }

        std::string sharedPath(const std::string &relative)
        {
            const char *env = std::getenv("FLEET_SHARED_DIR");
            const std::string root = env ? std::string(env) : std::string(FLEET_SOURCE_DIR) + "/../shared";
            const std::string path = root + "/" + relative;
            if (!std::filesystem::exists(path))
                throw std::runtime_error("shared test data not found: " + path + " (set FLEET_SHARED_DIR)");
            return path;
        }

        std::string tempDir(const std::string &tag)
        {
            const auto dir = std::filesystem::temp_directory_path() /
                             ("fleet-test-" + tag + "-" + std::to_string(::getpid()));
            std::filesystem::remove_all(dir);
            std::filesystem::create_directories(dir);
            return dir.string();
        }

        std::string writeFile(const std::string &path, const std::string &text)
        {
            std::ofstream out(path, std::ios::binary);
            out << text;
            if (!out)
                throw std::runtime_error("cannot write " + path);
            return path;
        }
    }  // namespace test
}  // namespace fleet
