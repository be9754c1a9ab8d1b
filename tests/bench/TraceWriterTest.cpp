// The trace CSV of `fleet run --trace`: one header line, then one row per robot per step, whose last column marks a
// step reverted against an obstacle (1) or not (0).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/report/TraceWriter.h"
#include "tests/support/TestData.h"

namespace
{
    std::vector<std::string> fields(const std::string &line)
    {
        std::vector<std::string> out;
        std::stringstream in(line);
        for (std::string field; std::getline(in, field, ',');)
            out.push_back(field);
        return out;
    }
}  // namespace

TEST(TraceWriter, TheLastColumnMarksRevertedSteps)
{
    const std::string path = fleet::test::tempDir("trace-writer") + "/trace.csv";
    {
        fleet::TraceWriter writer(path);
        fleet::TraceRow moved;
        moved.step = 4;
        moved.truth = {2.5, 1.5, 0.0};
        moved.command = {1.0, 0.0};
        moved.belief.mean = {2.5, 1.5, 0.0};
        moved.belief.covariance = Eigen::Matrix3d::Identity() * 0.01;
        fleet::TraceRow blocked = moved;
        blocked.step = 5;
        blocked.reverted = true;
        writer.write(moved);
        writer.write(blocked);
    }
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);)
        rows.push_back(fields(line));
    ASSERT_EQ(rows.size(), 3u);
    ASSERT_EQ(rows[0].size(), 20u);
    EXPECT_EQ(rows[0].back(), "reverted");
    for (std::size_t k = 1; k < rows.size(); ++k)
        ASSERT_EQ(rows[k].size(), rows[0].size());
    EXPECT_EQ(rows[1][0], "4");
    EXPECT_EQ(rows[1].back(), "0");
    EXPECT_EQ(rows[2][0], "5");
    EXPECT_EQ(rows[2].back(), "1");
}
