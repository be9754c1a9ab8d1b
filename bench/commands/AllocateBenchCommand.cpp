// `fleet allocate-bench`: runtime and expected utility of every allocator on generated warehouse epochs
// (allocation/InstanceGenerator.h), from 4 robots x 10 tasks up; the table of docs/allocation.md.
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "allocation/AllocatorRegistry.h"
#include "allocation/InstanceGenerator.h"
#include "allocation/LagrangianBound.h"
#include "allocation/io/InstanceYaml.h"
#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/Progress.h"
#include "bench/cli/ComponentOptions.h"
#include "bench/cli/Parse.h"
#include "core/Error.h"
#include "core/TravelTimes.h"
#include "core/io/MapIO.h"

namespace
{
    using namespace fleet::allocation;

    struct Size
    {
        int robots, tasks;
    };

    std::vector<Size> parseSizes(const std::string &text)
    {
        std::vector<Size> out;
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
        {
            Size s{};
            char x = 0;
            std::stringstream one(item);
            if (!(one >> s.robots >> x >> s.tasks) || x != 'x' || s.robots < 1 || s.tasks < 1)
                throw fleet::InputError("--sizes", "expected RxT[,RxT...], got '" + item + "'");
            out.push_back(s);
        }
        return out;
    }

    std::vector<std::string> split(const std::string &text)
    {
        std::vector<std::string> out;
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
            out.push_back(item);
        return out;
    }

    TravelModel modelNamed(const std::string &name)
    {
        if (name == "deterministic")
            return TravelModel::deterministic();
        if (name == "discrete")
            return TravelModel::discrete({{0.25, 0.75}, {0.5, 1.0}, {0.25, 1.5}});
        throw fleet::InputError("--models", "expected deterministic or discrete, got '" + name + "'");
    }

    /** One instance of \e family (allocation/InstanceGenerator.h). */
    AllocationProblem generate(const std::string &family, const fleet::OccupancyGrid &grid,
                               const fleet::TravelTimes &travel, const Size &size, std::uint64_t seed,
                               const std::string &modelName)
    {
        if (family == "mixed")
        {
            MixedOptions o;
            o.robots = size.robots;
            o.tasks = size.tasks;
            o.seed = seed;
            return generateMixedInstance(o, modelNamed(modelName));
        }
        GeneratorOptions o;
        o.robots = size.robots;
        o.tasks = size.tasks;
        o.seed = seed;
        return generateInstance(grid, travel, o, modelNamed(modelName));
    }

    /** Writes \e problem as an instance file whose travel is \e map (a path relative to \e dir or absolute) at
        \e speed. */
    void saveInstance(const AllocationProblem &problem, const std::string &dir, const std::string &name,
                      const std::string &map, double speed)
    {
        const fleet::cli::OutputFile file(dir + "/" + name, "--save-instances");
        file.write(writeInstance(problem, map, speed));
    }

    /** CPU time of this thread, seconds: robust to other processes sharing the machine. */
    double threadCpuSeconds()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }

    /** One allocator configuration of the benchmark. */
    struct Solver
    {
        fleet::ComponentSpec spec;
        std::string label;  ///< the spec as written
        AllocatorInfo info;
        int taskLimit{0};  ///< largest epoch it runs on (0 = any): its max_tasks parameter, else the registry's
    };

    std::vector<Solver> solversFrom(const std::vector<std::string> &items)
    {
        const auto &registry = AllocatorRegistry::instance();
        std::vector<fleet::ComponentSpec> specs;
        if (items.empty())
            for (const std::string &name : registry.names())
                specs.push_back({name, {}});
        else
            specs = fleet::cli::parseComponentSpecs(items, "--solver");
        std::vector<Solver> out;
        for (const fleet::ComponentSpec &spec : specs)
        {
            Solver s{spec, fleet::toString(spec), registry.info(spec.name, "--solver"), 0};
            const auto allocator = registry.create(spec, "--solver");  // bad parameters fail before any run
            s.taskLimit = intParam(*allocator, "max_tasks", s.info.benchTaskLimit);
            for (const Solver &other : out)
                if (other.label == s.label)
                    throw fleet::InputError("--solver", "'" + s.label + "' given twice");
            out.push_back(std::move(s));
        }
        return out;
    }

    struct Row
    {
        std::string model, solver;
        Size size;
        int runs{0}, certified{0};
        double timeSum{0}, timeMax{0}, cpuSum{0}, cpuMax{0}, utilitySum{0}, ratioToReferenceSum{0}, gapSum{0};
        double certifiedGapSum{0}, certifiedGapMax{0};  ///< gap_bound / upper_bound
        int ratioRuns{0}, gapRuns{0};
        int skipped{0};  ///< instances above the allocator's task limit
        std::size_t nodesMax{0};
    };

    int runBench(const std::vector<std::string> &args)
    {
        CLI::App app{"Allocator runtime and expected utility on generated warehouse epochs", "allocate-bench"};
        std::string map = "data/movingai/maps/warehouse-20-40-10-2-2.map";
        std::string sizes = "4x10,4x14,8x20,10x40,20x100,50x250";
        std::vector<std::string> solverItems;
        std::string models = "deterministic,discrete";
        std::string reference = "scoba";
        std::string family = "warehouse";
        std::string saveDir;
        std::string jsonPath;
        int seeds = 5;
        std::uint64_t firstSeed = 1;
        CLI::Option *mapOption =
            app.add_option("--map", map, "map file (MovingAI, ROS YAML or ASCII; warehouse family)");
        app.add_option("--family", family,
                       "instance family: warehouse (on --map) or mixed (loose, medium, tight, chained and nested "
                       "windows on a 20 x 20 grid, docs/allocation.md)")
            ->check(CLI::IsMember({"warehouse", "mixed"}))
            ->capture_default_str();
        app.add_option("--save-instances", saveDir,
                       "also write every generated instance as DIR/FAMILY-MODEL-RxT-SEED.yaml (explicit travel "
                       "matrices, for fleet allocate)");
        app.add_option("--sizes", sizes, "comma-separated ROBOTSxTASKS");
        app.add_option("--solver", solverItems,
                       "allocator NAME or NAME:key=value,... (repeatable; default: every registered one: " +
                           AllocatorRegistry::instance().knownNames() + ")");
        CLI::Option *referenceOption =
            app.add_option("--reference", reference,
                           "the --solver whose expected utility the E[U] ratio column divides by (default: scoba "
                           "when it runs, else the first --solver)");
        app.add_option("--models", models, "comma-separated travel models: deterministic, discrete");
        app.add_option("--seeds", seeds, "instances per size")->check(CLI::PositiveNumber);
        app.add_option("--first-seed", firstSeed, "seed of the first instance");
        for (const char *removed : {"--solvers", "--scoba-max-tasks", "--exact-max-tasks", "--scoba-time-budget"})
            fleet::cli::addRemovedOption(app, removed,
                                         "give each allocator as --solver NAME:key=value,... (e.g. "
                                         "--solver scoba:time_budget=0.5, --solver exact:max_tasks=16); an "
                                         "allocator runs on epochs up to its task limit (docs/allocation.md)");
        app.add_option("--json", jsonPath, "also write every run as JSON to FILE ('-' = standard output)");
        bool quiet = false;
        app.add_flag("--quiet", quiet, "no progress line on stderr");
        const int parsed = fleet::cli::parse(app, args);
        if (parsed >= 0)
            return parsed;
        const fleet::cli::OutputFile jsonFile(jsonPath, "--json");  // checked before any work
        if (!saveDir.empty())
            fleet::cli::prepareOutputDirectory(saveDir, "--save-instances");

        const std::vector<Solver> solvers = solversFrom(solverItems);
        bool referenceListed = false;
        for (const Solver &s : solvers)
            referenceListed = referenceListed || s.label == reference;
        if (!referenceListed && referenceOption->count() == 0)
        {
            reference = solvers.front().label;
            referenceListed = true;
        }
        if (!referenceListed)
            throw fleet::InputError("--reference", "'" + reference + "' is not among the --solver configurations");
        if (family == "mixed" && mapOption->count() > 0)
            throw fleet::InputError("--map", "the mixed family uses its own 20 x 20 grid, not a map");
        const bool warehouse = family == "warehouse";
        const fleet::OccupancyGrid grid = warehouse ? fleet::readMap(map) : fleet::OccupancyGrid(1, 1);
        const fleet::TravelTimes travel(grid, 1.0);
        // The saved instances' travel: the warehouse map itself, or the mixed family's open grid written beside them.
        std::string savedMap;
        if (!saveDir.empty() && warehouse)
        {
            char *full = realpath(map.c_str(), nullptr);
            savedMap = full ? full : map;
            std::free(full);
        }
        else if (!saveDir.empty())
        {
            savedMap = "mixed-grid.grid";
            std::ostringstream text;
            fleet::writeAsciiMap(text, fleet::OccupancyGrid(MixedOptions().side, MixedOptions().side));
            fleet::cli::OutputFile(saveDir + "/" + savedMap, "--save-instances").write(text.str());
        }
        nlohmann::json runs = nlohmann::json::array();
        std::vector<Row> rows;
        const std::size_t instances = split(models).size() * parseSizes(sizes).size() * static_cast<std::size_t>(seeds);
        fleet::cli::Progress progress("fleet allocate-bench", instances, "instances", quiet);
        std::size_t instancesDone = 0;
        for (const std::string &modelName : split(models))
            for (const Size &size : parseSizes(sizes))
            {
                std::vector<Row> block;
                for (const Solver &s : solvers)
                    block.push_back({modelName, s.label, size});
                for (int k = 0; k < seeds; ++k)
                {
                    const std::uint64_t seed = firstSeed + static_cast<std::uint64_t>(k);
                    const AllocationProblem problem = generate(family, grid, travel, size, seed, modelName);
                    if (!saveDir.empty())
                        saveInstance(problem, saveDir,
                                     family + "-" + modelName + "-" + std::to_string(size.robots) + "x" +
                                         std::to_string(size.tasks) + "-" + std::to_string(seed) + ".yaml",
                                     savedMap, warehouse ? 1.0 : MixedOptions().speed);
                    double referenceValue = -1.0, exactValue = -1.0;
                    std::vector<AllocationResult> results(block.size());
                    std::vector<double> cpu(block.size(), 0.0);
                    std::vector<bool> ran(block.size(), false);
                    for (std::size_t b = 0; b < block.size(); ++b)
                    {
                        const Solver &solver = solvers[b];
                        if (solver.taskLimit > 0 && size.tasks > solver.taskLimit)
                        {
                            ++block[b].skipped;
                            continue;
                        }
                        auto allocator = AllocatorRegistry::instance().create(solver.spec, "--solver");
                        const double cpuStart = threadCpuSeconds();
                        results[b] = allocator->allocate(problem);
                        cpu[b] = threadCpuSeconds() - cpuStart;
                        ran[b] = true;
                        if (solver.label == reference)
                            referenceValue = results[b].expectedUtility;
                        if (solver.info.oracle && results[b].certified)
                            exactValue = results[b].expectedUtility;
                    }
                    // One Lagrangian upper bound per instance, towards the best allocation found.
                    double best = 0.0;
                    for (std::size_t b = 0; b < block.size(); ++b)
                        if (ran[b])
                            best = std::max(best, results[b].expectedUtility);
                    const double upper = lagrangianBound(problem, best).bound;
                    for (std::size_t b = 0; b < block.size(); ++b)
                        if (ran[b])
                            attachGapBound(results[b], upper);
                    progress.update(++instancesDone);
                    for (std::size_t b = 0; b < block.size(); ++b)
                    {
                        if (!ran[b])
                            continue;
                        const AllocationResult &r = results[b];
                        Row &row = block[b];
                        ++row.runs;
                        row.certified += r.certified ? 1 : 0;
                        const double certifiedGap = r.upperBound > 0.0 ? r.gapBound / r.upperBound : 0.0;
                        row.certifiedGapSum += certifiedGap;
                        row.certifiedGapMax = std::max(row.certifiedGapMax, certifiedGap);
                        row.timeSum += r.runtimeSeconds;
                        row.timeMax = std::max(row.timeMax, r.runtimeSeconds);
                        row.cpuSum += cpu[b];
                        row.cpuMax = std::max(row.cpuMax, cpu[b]);
                        row.utilitySum += r.expectedUtility;
                        row.nodesMax = std::max(row.nodesMax, r.nodesExpanded);
                        if (referenceValue > 0.0)
                        {
                            row.ratioToReferenceSum += r.expectedUtility / referenceValue;
                            ++row.ratioRuns;
                        }
                        if (exactValue > 0.0)
                        {
                            row.gapSum += (exactValue - r.expectedUtility) / exactValue;
                            ++row.gapRuns;
                        }
                        runs.push_back({{"model", modelName},
                                        {"robots", size.robots},
                                        {"tasks", size.tasks},
                                        {"seed", seed},
                                        {"solver", block[b].solver},
                                        {"expected_utility", r.expectedUtility},
                                        {"runtime_s", r.runtimeSeconds},
                                        {"cpu_s", cpu[b]},
                                        {"low_level_states", r.lowLevelStates},
                                        {"gap_bound", r.gapBound},
                                        {"upper_bound", r.upperBound},
                                        {"nodes_expanded", r.nodesExpanded},
                                        {"certified", r.certified},
                                        {"budget_exhausted", r.budgetExhausted}});
                    }
                }
                rows.insert(rows.end(), block.begin(), block.end());
            }

        std::cout
            << "| model | robots x tasks | solver | runs | mean CPU (ms) | max CPU (ms) | max wall (ms) | mean E[U] | "
               "E[U] / "
            << reference << " | gap to exact | certified gap (mean / max) | certified |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        progress.finish();
        std::cout << std::fixed;
        for (const Row &r : rows)
        {
            if (r.runs == 0)
                continue;
            std::cout << "| " << r.model << " | " << r.size.robots << " x " << r.size.tasks << " | " << r.solver
                      << " | " << r.runs << " | " << std::setprecision(3) << 1000.0 * r.cpuSum / r.runs << " | "
                      << 1000.0 * r.cpuMax << " | " << 1000.0 * r.timeMax << " | " << r.utilitySum / r.runs << " | ";
            if (r.ratioRuns > 0)
                std::cout << std::setprecision(3) << r.ratioToReferenceSum / r.ratioRuns;
            else
                std::cout << "-";
            std::cout << " | ";
            if (r.gapRuns > 0)
                std::cout << std::setprecision(2) << 100.0 * r.gapSum / r.gapRuns << " %";
            else
                std::cout << "-";
            std::cout << " | " << std::setprecision(2) << 100.0 * r.certifiedGapSum / r.runs << " % / "
                      << 100.0 * r.certifiedGapMax << " %";
            std::cout << " | " << r.certified << "/" << r.runs << " |\n";
        }
        for (const Row &r : rows)
            if (r.skipped > 0)
                std::cout << "\n"
                          << r.solver << " skipped on " << r.skipped << " " << r.model << " " << r.size.robots << " x "
                          << r.size.tasks << " instances: more tasks than its limit of "
                          << std::find_if(solvers.begin(), solvers.end(),
                                          [&r](const Solver &s) { return s.label == r.solver; })
                                 ->taskLimit
                          << "\n";
        if (!jsonPath.empty())
        {
            const std::string text = runs.dump(2) + "\n";
            jsonFile.write(text);
        }
        return 0;
    }
}  // namespace

FLEET_REGISTER_COMMAND(allocateBench, "allocate-bench",
                       "allocator runtime and expected utility on generated warehouse epochs", runBench);
