// What a policy benchmark log says about what ran: the scenario and map files with content hashes (FNV-1a,
// checked against its published test vectors), fleet's version with its commit, an experiment name the
// converter keeps whole; logs of different maps or scenarios are not pooled, the same files by other paths are.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "allocation/policies/Policy.h"
#include "bench/report/ContentHash.h"
#include "bench/report/PolicyBenchmark.h"
#include "core/Error.h"
#include "fleet/Version.h"
#include "tests/bench/BenchTestSupport.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet;

    std::string bytesOf(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** The default scenario's settings on a MovingAI map, shortened for a test. */
    Scenario onMap(const std::string &map)
    {
        Scenario sc = defaultScenario();
        sc.name = "metadata test";
        sc.map.file = map;
        sc.maxSteps = 60;
        sc.robotStarts.clear();
        sc.robotCount = 2;
        sc.tasks.clear();
        sc.taskGenerator.count = 2;
        return sc;
    }

    std::string runAndLog(const Scenario &sc, const std::string &path)
    {
        PolicyBenchmarkOptions o;
        o.episodes = 1;
        o.seed = 3;
        PolicyBenchmark bench(sc, {{"greedy", [](const World &w) { return makePolicy("greedy", w); }, {}}}, o);
        bench.run();
        bench.saveLog(path);
        return path;
    }
}  // namespace

TEST(ContentHash, MatchesTheFnv1a64TestVectors)
{
    // Published FNV-1a 64-bit values (Fowler/Noll/Vo test suite).
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    EXPECT_EQ(contentHash("a"), "fnv1a64:af63dc4c8601ec8c");
    EXPECT_NE(fnv1a64(std::string("a\0b", 3)), fnv1a64("a"));  // bytes after a NUL count
    const std::string dir = test::tempDir("content-hash");
    EXPECT_EQ(fileContentHash(test::writeFile(dir + "/f", "foobar"), "--x"), "fnv1a64:85944171f73967e8");
    EXPECT_EQ(fileContentHash(test::writeFile(dir + "/empty", ""), "--x"), "fnv1a64:cbf29ce484222325");
    test::expectInputError([&] { fileContentHash(dir + "/missing", "--map"); }, {"--map", "missing"});
}

TEST(LogMetadata, RecordsScenarioMapVersionAndAConverterSafeName)
{
    const std::string dir = test::tempDir("log-metadata");
    const std::string map = test::movingAiPath("maps/empty-8-8.map");
    const test::ParsedLog log = test::parseLog(runAndLog(onMap(map), dir + "/a.log"));
    EXPECT_EQ(log.firstLine, std::string("fleet version ") + FLEET_VERSION + "+" + FLEET_COMMIT);
    EXPECT_NE(std::string(FLEET_COMMIT), "");
    EXPECT_EQ(log.experiment, "metadata_test");  // the converter keeps the last word only
    const auto &p = log.experimentProperties;
    EXPECT_EQ(p.at("map_file TEXT"), map);
    EXPECT_EQ(p.at("map_hash TEXT"), contentHash(bytesOf(map)));
    EXPECT_EQ(p.at("scenario_file TEXT"), "<embedded default>");
    EXPECT_EQ(p.at("scenario_hash TEXT"), contentHash(bytesOf(test::sourcePath("data/default.yaml"))));
    EXPECT_EQ(p.at("robots INTEGER"), "2");

    const std::string db = dir + "/a.db";
    ASSERT_EQ(test::convertLogs({dir + "/a.log"}, db), 0) << "see " << db << ".out";
    EXPECT_EQ(test::query(db, "SELECT name, map_hash, version FROM experiments"),
              (std::vector<std::string>{"metadata_test," + contentHash(bytesOf(map)) + ",\"fleet " + FLEET_VERSION +
                                        "+" + FLEET_COMMIT + "\""}));

    // A generated map has no file: the scenario's hash covers its generator parameters.
    const test::ParsedLog generated = test::parseLog(runAndLog(defaultScenario(), dir + "/g.log"));
    EXPECT_EQ(generated.experimentProperties.at("map_hash TEXT"), "generated");
    EXPECT_NE(generated.experimentProperties.at("map_file TEXT").find("generated"), std::string::npos);
}

TEST(LogMetadata, LogsOfOtherMapsAreNotPooledButOtherPathsToTheSameFileAre)
{
    const std::string dir = test::tempDir("log-pooling");
    const std::string empty = test::movingAiPath("maps/empty-8-8.map");
    const std::string copy = dir + "/copy-of-empty.map";
    std::filesystem::copy_file(empty, copy);
    // Same map name and scenario, another map content: a file edited between two shards.
    const std::string edited = dir + "/edited/empty-8-8.map";
    std::filesystem::create_directories(dir + "/edited");
    std::string text = bytesOf(empty);
    text[text.rfind('.')] = '@';  // one free cell becomes an obstacle
    test::writeFile(edited, text);

    const std::string a = runAndLog(onMap(empty), dir + "/a.log");
    Scenario viaCopy = onMap(copy);
    const std::string b = runAndLog(viaCopy, dir + "/b.log");
    const std::string c = runAndLog(onMap(edited), dir + "/c.log");
    // b repeats a's run (same seed and episode) on the same content: pooling it is refused only as a duplicate.
    test::expectInputError([&] { readBenchmarkLogs({a, b}); }, {"already in the logs"});
    test::expectInputError([&] { readBenchmarkLogs({a, c}); }, {"map_hash", "not pooled"});
    // Told to table campaigns apart, the logs group by content: a and b (the same map by two paths) together.
    EXPECT_EQ(groupLogsByCampaign({a, c, b}), (std::vector<std::vector<std::string>>{{a, b}, {c}}));
    const BenchmarkLogContents one = readBenchmarkLogs({c});
    EXPECT_EQ(one.versions, (std::vector<std::string>{std::string(FLEET_VERSION) + "+" + FLEET_COMMIT}));
}
