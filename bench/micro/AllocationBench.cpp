// Allocator runtime on generated warehouse epochs (allocation/InstanceGenerator.h), deterministic travel, and for
// SCoBA and CBBA also the 3-point travel distribution of `fleet allocate-bench` (BM_*Discrete).
// Counters: expected utility and whether the result is certified optimal (SCoBA: partition objective).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <tuple>

#include "allocation/AllocatorRegistry.h"
#include "allocation/InstanceGenerator.h"
#include "core/TravelTimes.h"
#include "core/io/MapIO.h"

namespace
{
    const fleet::allocation::AllocationProblem &instance(int robots, int tasks, bool discrete = false)
    {
        static const fleet::OccupancyGrid grid =
            fleet::readMovingAiMap(std::string(FLEET_SOURCE_DIR) + "/data/movingai/maps/warehouse-20-40-10-2-2.map");
        static const fleet::TravelTimes travel(grid, 1.0);
        static std::map<std::tuple<int, int, bool>, std::unique_ptr<fleet::allocation::AllocationProblem>> cache;
        auto &slot = cache[{robots, tasks, discrete}];
        if (!slot)
        {
            fleet::allocation::GeneratorOptions o;
            o.robots = robots;
            o.tasks = tasks;
            o.seed = 1;
            using fleet::allocation::TravelModel;
            const auto model = discrete ? TravelModel::discrete({{0.25, 0.75}, {0.5, 1.0}, {0.25, 1.5}})
                                        : TravelModel::deterministic();
            slot = std::make_unique<fleet::allocation::AllocationProblem>(
                fleet::allocation::generateInstance(grid, travel, o, model));
        }
        return *slot;
    }

    void runAllocator(benchmark::State &state, const char *solver, bool discrete = false)
    {
        const auto &problem = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), discrete);
        double utility = 0.0, certified = 0.0;
        for (auto _ : state)
        {
            auto allocator = fleet::allocation::AllocatorRegistry::instance().create({solver, {}});
            const auto result = allocator->allocate(problem);
            utility = result.expectedUtility;
            certified = result.certified ? 1.0 : 0.0;
            benchmark::DoNotOptimize(utility);
        }
        state.counters["expected_utility"] = utility;
        state.counters["certified"] = certified;
    }

    void BM_Scoba(benchmark::State &state)
    {
        runAllocator(state, "scoba");
    }
    void BM_ScobaDiscrete(benchmark::State &state)
    {
        runAllocator(state, "scoba", true);
    }
    void BM_CbbaDiscrete(benchmark::State &state)
    {
        runAllocator(state, "cbba", true);
    }
    void BM_Ratio(benchmark::State &state)
    {
        runAllocator(state, "ratio");
    }
    void BM_Nearest(benchmark::State &state)
    {
        runAllocator(state, "nearest");
    }
    void BM_Cbba(benchmark::State &state)
    {
        runAllocator(state, "cbba");
    }
    void BM_Exact(benchmark::State &state)
    {
        runAllocator(state, "exact");
    }
}  // namespace

BENCHMARK(BM_Scoba)->Args({4, 10})->Args({8, 20})->Args({10, 40})->Args({20, 100})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScobaDiscrete)
    ->Args({4, 10})
    ->Args({8, 20})
    ->Args({10, 40})
    ->Args({20, 100})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CbbaDiscrete)->Args({20, 100})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ratio)->Args({4, 10})->Args({20, 100})->Args({50, 250})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nearest)->Args({4, 10})->Args({20, 100})->Args({50, 250})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cbba)->Args({4, 10})->Args({20, 100})->Args({50, 250})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact)->Args({4, 10})->Args({4, 14})->Unit(benchmark::kMillisecond);
