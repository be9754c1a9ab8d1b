// The replay viewer: the data embedded in the HTML decodes (with the test's own decoder) to the poses the episode
// trace reports; in a real headless Chromium the page loads without a JavaScript error, honours the time in the
// URL fragment, and paints each robot's colour where the trace says the robot is at that time.
#include <gtest/gtest.h>

#include <cairo.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "allocation/policies/Policy.h"
#include "bench/report/MapfReplay.h"
#include "bench/report/Replay.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet;

    struct RecordedEpisode
    {
        World world;
        EpisodeResult result;
        std::map<int, std::vector<Pose>> truthByStep;  ///< step -> pose per robot, from the trace
        std::string html;
    };

    RecordedEpisode recordEpisode(const std::string &dir, int maxSteps)
    {
        Scenario sc = defaultScenario();
        sc.maxSteps = maxSteps;
        RecordedEpisode e{buildWorld(sc, 3), {}, {}, dir + "/episode.html"};
        auto policy = makePolicy("greedy", e.world);
        ReplayRecorder recorder(e.world, sc.maxSteps);
        EpisodeOptions options;
        options.traceScans = true;
        options.trace = [&](const TraceRow &row)
        {
            auto &poses = e.truthByStep[row.step];
            poses.resize(static_cast<std::size_t>(e.world.robotCount()));
            poses[static_cast<std::size_t>(row.robot)] = row.truth;
            recorder.record(row);
        };
        e.result = runEpisode(e.world, *policy, options);
        recorder.write(e.html, e.result, "greedy - test");
        return e;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** The JSON between the data script's tags, with the viewer's "<\/" escape undone. */
    nlohmann::json embeddedData(const std::string &html)
    {
        const std::string open = "<script id=\"fleet-data\" type=\"application/json\">";
        const std::size_t a = html.find(open);
        const std::size_t b = html.find("</script>", a);
        if (a == std::string::npos || b == std::string::npos)
            throw std::runtime_error("no data script in the replay");
        return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
    }

    std::vector<int> decodeInt16(const std::string &b64)
    {
        auto sextet = [](char c) -> int
        {
            if (c >= 'A' && c <= 'Z')
                return c - 'A';
            if (c >= 'a' && c <= 'z')
                return c - 'a' + 26;
            if (c >= '0' && c <= '9')
                return c - '0' + 52;
            return c == '+' ? 62 : 63;
        };
        std::vector<unsigned char> bytes;
        for (std::size_t i = 0; i + 3 < b64.size(); i += 4)
        {
            const int v = (sextet(b64[i]) << 18) | (sextet(b64[i + 1]) << 12) |
                          ((b64[i + 2] == '=' ? 0 : sextet(b64[i + 2])) << 6) |
                          (b64[i + 3] == '=' ? 0 : sextet(b64[i + 3]));
            bytes.push_back(static_cast<unsigned char>(v >> 16));
            if (b64[i + 2] != '=')
                bytes.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
            if (b64[i + 3] != '=')
                bytes.push_back(static_cast<unsigned char>(v & 0xff));
        }
        std::vector<int> out;
        for (std::size_t i = 0; i + 1 < bytes.size(); i += 2)
        {
            const int u = bytes[i] | (bytes[i + 1] << 8);
            out.push_back(u >= 32768 ? u - 65536 : u);
        }
        return out;
    }

    std::string chromium()
    {
        for (const char *c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
            if (std::filesystem::exists(c))
                return c;
        return "";
    }

    /** Runs headless Chromium on \e url; returns its stdout (the DOM with --dump-dom), stderr in \e log. */
    std::string runChromium(const std::string &dir, const std::string &url, const std::string &extra, std::string &log)
    {
        const std::string out = dir + "/chromium.out", err = dir + "/chromium.err";
        const std::string cmd = chromium() +
                                " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                                " --disable-background-networking --disable-component-update --disable-sync"
                                " --enable-logging=stderr --v=0 --user-data-dir=" +
                                dir + "/profile --window-size=1200,800 --virtual-time-budget=3000 " + extra + " '" +
                                url + "' > " + out + " 2> " + err;
        const int rc = std::system(cmd.c_str());
        log = readAll(err);
        EXPECT_EQ(rc, 0) << cmd << "\n" << log;
        return readAll(out);
    }

    nlohmann::json pageStatus(const std::string &dom)
    {
        const std::string open = "<pre id=\"fleet-status\" hidden=\"\">";
        const std::size_t a = dom.find(open);
        const std::size_t b = dom.find("</pre>", a);
        if (a == std::string::npos || b == std::string::npos)
            throw std::runtime_error("no status element in the DOM: " + dom.substr(0, 400));
        return nlohmann::json::parse(dom.substr(a + open.size(), b - a - open.size()));
    }

    /** The viewer's palette for robots 0..9 (the colours of the figures), written out here independently. */
    std::array<int, 3> robotRgb(int i)
    {
        static const int palette[10][3] = {
            {0x1f, 0x77, 0xb4}, {0xff, 0x7f, 0x0e}, {0x2c, 0xa0, 0x2c}, {0xd6, 0x27, 0x28}, {0x94, 0x67, 0xbd},
            {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}, {0x7f, 0x7f, 0x7f}, {0xbc, 0xbd, 0x22}, {0x17, 0xbe, 0xcf}};
        return {palette[i % 10][0], palette[i % 10][1], palette[i % 10][2]};
    }
}  // namespace

TEST(Replay, EmbeddedFramesDecodeToTheTracedPoses)
{
    const std::string dir = test::tempDir("replay-data");
    const RecordedEpisode e = recordEpisode(dir, 300);
    const nlohmann::json d = embeddedData(readAll(e.html));
    ASSERT_EQ(d["robots"].get<int>(), e.world.robotCount());
    const int fields = d["fields"].get<int>();
    const double ps = d["positionScale"].get<double>();
    const std::vector<int> frames = decodeInt16(d["frames"].get<std::string>());
    const auto times = d["frameTimes"].get<std::vector<double>>();
    ASSERT_EQ(frames.size(), times.size() * static_cast<std::size_t>(e.world.robotCount() * fields));
    // frame 0 holds the start poses; frame k > 0 the poses after step k - 1 (stride 1 for 4 robots)
    const std::size_t n = static_cast<std::size_t>(e.world.robotCount());
    for (std::size_t i = 0; i < n; ++i)
    {
        EXPECT_NEAR(frames[i * fields] / ps, e.world.starts[i].x, 0.01);
        EXPECT_NEAR(frames[i * fields + 1] / ps, e.world.starts[i].y, 0.01);
    }
    int checked = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
    {
        const int step = static_cast<int>(std::lround(times[k] / e.world.scenario.dt)) - 1;
        const auto &poses = e.truthByStep.at(step);
        for (std::size_t i = 0; i < n; ++i, ++checked)
        {
            EXPECT_NEAR(frames[(k * n + i) * fields] / ps, poses[i].x, 0.006);
            EXPECT_NEAR(frames[(k * n + i) * fields + 1] / ps, poses[i].y, 0.006);
        }
    }
    EXPECT_EQ(checked, 300 * static_cast<int>(n));
    EXPECT_EQ(d["tasks"].size(), e.world.tasks.size());
    EXPECT_EQ(d["plans"].size(), n);
}

TEST(Replay, ChromiumShowsEveryRobotWhereTheTraceSaysAtTheLinkedTime)
{
    if (chromium().empty())
        GTEST_SKIP() << "Debian's chromium is not installed (apt-get install chromium): browser test not run";
    const std::string dir = test::tempDir("replay-browser");
    const RecordedEpisode e = recordEpisode(dir, 400);
    for (const double t : {0.0, 12.5, 31.7})
    {
        std::string log;
        std::ostringstream hash;
        hash << "#t=" << t << "&size=1100x600";
        const std::string url = "file://" + e.html + hash.str();
        const nlohmann::json status = pageStatus(runChromium(dir, url, "--dump-dom", log));
        EXPECT_TRUE(status["ready"].get<bool>());
        EXPECT_TRUE(status["errors"].empty()) << status.dump();
        EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
        EXPECT_NEAR(status["t"].get<double>(), t, 1e-9);

        const std::string png = dir + "/shot.png";
        runChromium(dir, url, "--screenshot=" + png, log);
        cairo_surface_t *surface = cairo_image_surface_create_from_png(png.c_str());
        ASSERT_EQ(cairo_surface_status(surface), CAIRO_STATUS_SUCCESS) << png;
        const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
        const int stride = cairo_image_surface_get_stride(surface);
        const unsigned char *pixels = cairo_image_surface_get_data(surface);
        const double scale = status["scale"].get<double>(), ox = status["ox"].get<double>(),
                     oy = status["oy"].get<double>();
        ASSERT_GT(scale, 5.0) << "the default map should be drawn at well over 5 px per cell";
        const int step = static_cast<int>(std::lround(t / e.world.scenario.dt)) - 1;
        for (int i = 0; i < e.world.robotCount(); ++i)
        {
            const Pose p = step < 0 ? e.world.starts[static_cast<std::size_t>(i)]
                                    : e.truthByStep.at(step)[static_cast<std::size_t>(i)];
            const int cx = static_cast<int>(std::lround(ox + p.x * scale));
            const int cy = static_cast<int>(std::lround(oy + p.y * scale));
            const auto want = robotRgb(i);
            int matching = 0;
            for (int y = cy - 3; y <= cy + 3; ++y)
                for (int x = cx - 3; x <= cx + 3; ++x)
                {
                    if (x < 0 || y < 0 || x >= w || y >= h)
                        continue;
                    const unsigned char *px = pixels + y * stride + 4 * x;  // BGRA in memory on little-endian
                    if (std::abs(px[2] - want[0]) < 30 && std::abs(px[1] - want[1]) < 30 &&
                        std::abs(px[0] - want[2]) < 30)
                        ++matching;
                }
            EXPECT_GE(matching, 20) << "robot " << i << " at t = " << t << " not drawn at pixel (" << cx << ", " << cy
                                    << ")";
        }
        cairo_surface_destroy(surface);
    }
}

TEST(Replay, MapfFramesFollowThePlanOneCellPerStep)
{
    planners::MapfProblem problem;
    problem.grid = OccupancyGrid(4, 2);
    problem.grid.setBlocked(3, 1, true);
    problem.starts = {{0, 0}, {3, 0}};
    problem.goals = {{2, 0}, {0, 1}};
    planners::MapfResult result;
    result.status = planners::MapfStatus::Solved;
    result.paths = {{{0, 0}, {1, 0}, {2, 0}}, {{3, 0}, {3, 0}, {2, 0}, {1, 0}, {1, 1}, {0, 1}}};
    const std::string path = test::tempDir("replay-mapf") + "/plan.html";
    writeMapfReplay(path, problem, result, "hand-made plan");
    const nlohmann::json d = embeddedData(readAll(path));
    const int fields = d["fields"].get<int>();
    const double ps = d["positionScale"].get<double>();
    const std::vector<int> frames = decodeInt16(d["frames"].get<std::string>());
    ASSERT_EQ(d["frameTimes"].size(), 6u);  // t = 0 .. makespan 5
    for (std::size_t t = 0; t < 6; ++t)
        for (std::size_t i = 0; i < 2; ++i)
        {
            const Cell c = result.paths[i][std::min(t, result.paths[i].size() - 1)];
            EXPECT_NEAR(frames[(t * 2 + i) * fields] / ps, c.x + 0.5, 1e-9) << "agent " << i << " t " << t;
            EXPECT_NEAR(frames[(t * 2 + i) * fields + 1] / ps, c.y + 0.5, 1e-9) << "agent " << i << " t " << t;
        }
    EXPECT_EQ(d["tasks"][1]["x"].get<int>(), 0);
    EXPECT_EQ(d["tasks"][1]["y"].get<int>(), 1);
}
