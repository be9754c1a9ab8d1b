// Random small allocation instances and brute-force oracles for the allocation tests. Written from the problem
// definition (paper §III-A, docs/scoba.md §3.1) without any code of the allocation library, so that the tests
// compare the library against an independent implementation.
#ifndef FLEET_TESTS_ALLOCATION_TESTINSTANCES_
#define FLEET_TESTS_ALLOCATION_TESTINSTANCES_

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <unordered_map>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "allocation/AllocationProblem.h"
#include "allocation/InstanceGenerator.h"

namespace fleet
{
    namespace test
    {
        struct TinyTask
        {
            int x, y;
            double release, deadline, duration, failDuration, utility;
        };
        struct TinyRobot
        {
            int x, y;
            double ready;
        };
        /** Manhattan distances between integer points: a metric, as map travel times are. */
        struct TinyInstance
        {
            std::vector<TinyRobot> robots;
            std::vector<TinyTask> tasks;
            std::vector<std::vector<double>> p;               // [robot][task]
            std::vector<std::pair<double, double>> outcomes;  // (probability, scale)
            bool robotSpecific{false};

            double rt(std::size_t i, std::size_t j) const
            {
                return std::abs(robots[i].x - tasks[j].x) + std::abs(robots[i].y - tasks[j].y);
            }
            double tt(std::size_t a, std::size_t b) const
            {
                return std::abs(tasks[a].x - tasks[b].x) + std::abs(tasks[a].y - tasks[b].y);
            }
        };

        enum class Model
        {
            Deterministic,   ///< deterministic travel, failure frees at Delta
            FailureReveal,   ///< deterministic travel, failure revealed at Delta^f <= Delta
            DiscreteTravel,  ///< 2-3 point travel distribution, Delta^f <= Delta
            RobotSpecific    ///< p_ij per robot, discrete travel
        };

        /** Integer times and dyadic scales, so that every comparison is exact. Windows are nested in part,
            releases tie in part, p in {0, 1} and between. */
        inline TinyInstance randomInstance(std::mt19937_64 &rng, int robots, int tasks, Model model)
        {
            auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
            TinyInstance in;
            for (int i = 0; i < robots; ++i)
                in.robots.push_back({uni(0, 6), uni(0, 6), static_cast<double>(uni(0, 2) == 0 ? uni(0, 4) : 0)});
            for (int j = 0; j < tasks; ++j)
            {
                TinyTask t{};
                t.x = uni(0, 6);
                t.y = uni(0, 6);
                if (j > 0 && uni(0, 3) == 0)
                {  // nested inside an earlier window
                    const TinyTask &o = in.tasks[static_cast<std::size_t>(uni(0, j - 1))];
                    t.release = o.release + uni(0, 2);
                    t.deadline = std::max(t.release, o.deadline - uni(0, 2));
                }
                else
                {
                    t.release = uni(0, 3) == 0 ? 0.0 : uni(0, 14);
                    t.deadline = t.release + uni(0, 16);
                }
                t.duration = uni(0, 4);
                t.failDuration = model == Model::Deterministic ? t.duration : uni(0, static_cast<int>(t.duration));
                t.utility = uni(0, 4) == 0 ? 1.0 : uni(1, 5);
                in.tasks.push_back(t);
            }
            static const double probs[] = {0.0, 1.0, 1.0, 0.5, 0.25, 0.75, 0.9};
            in.robotSpecific = model == Model::RobotSpecific;
            std::vector<double> base(static_cast<std::size_t>(tasks));
            for (auto &b : base)
                b = probs[uni(0, 6)];
            for (int i = 0; i < robots; ++i)
            {
                in.p.push_back(base);
                if (in.robotSpecific)
                    for (auto &v : in.p.back())
                        v = probs[uni(0, 6)];
            }
            if (model == Model::DiscreteTravel || model == Model::RobotSpecific)
            {
                if (uni(0, 1) == 0)
                    in.outcomes = {{0.5, 1.0}, {0.25, 1.5}, {0.25, 2.0}};
                else
                    in.outcomes = {{0.25, 0.5}, {0.75, 1.25}};
            }
            else
                in.outcomes = {{1.0, 1.0}};
            return in;
        }

        /** A mixed-family epoch (allocation/InstanceGenerator.h) small enough for the oracles: 1-3 robots and
            minTasks .. minTasks + spread - 1 tasks, both from the seed. */
        inline allocation::AllocationProblem smallMixedInstance(std::uint64_t seed, int minTasks, int spread)
        {
            allocation::MixedOptions o;
            o.robots = 1 + static_cast<int>(seed % 3);
            o.tasks = minTasks + static_cast<int>(seed % static_cast<std::uint64_t>(spread));
            o.seed = seed;
            return allocation::generateMixedInstance(o);
        }

        inline allocation::AllocationProblem toProblem(const TinyInstance &in)
        {
            std::vector<allocation::RobotStart> robots;
            for (std::size_t i = 0; i < in.robots.size(); ++i)
                robots.push_back({static_cast<int>(i), {in.robots[i].x, in.robots[i].y}, in.robots[i].ready});
            std::vector<Task> tasks;
            for (std::size_t j = 0; j < in.tasks.size(); ++j)
            {
                const TinyTask &t = in.tasks[j];
                Task task;
                task.id = static_cast<int>(j);
                task.cell = {t.x, t.y};
                task.release = t.release;
                task.deadline = t.deadline;
                task.duration = t.duration;
                task.utility = t.utility;
                task.success = in.p[0][j];
                tasks.push_back(task);
            }
            std::vector<std::vector<double>> rt(in.robots.size()), tt(in.tasks.size());
            for (std::size_t i = 0; i < in.robots.size(); ++i)
                for (std::size_t j = 0; j < in.tasks.size(); ++j)
                    rt[i].push_back(in.rt(i, j));
            for (std::size_t a = 0; a < in.tasks.size(); ++a)
                for (std::size_t b = 0; b < in.tasks.size(); ++b)
                    tt[a].push_back(in.tt(a, b));
            std::vector<allocation::TravelOutcome> outcomes;
            for (const auto &o : in.outcomes)
                outcomes.push_back({o.first, o.second});
            allocation::AllocationProblem problem(robots, tasks, rt, tt, allocation::TravelModel::discrete(outcomes));
            for (std::size_t j = 0; j < in.tasks.size(); ++j)
                problem.setFailureDuration(j, in.tasks[j].failDuration);
            if (in.robotSpecific)
                for (std::size_t i = 0; i < in.robots.size(); ++i)
                    for (std::size_t j = 0; j < in.tasks.size(); ++j)
                        problem.setSuccess(i, j, in.p[i][j]);
            return problem;
        }

        /** Brute-force expectimax of one robot over (location, time, remaining tasks): every action the
            model allows is tried (attempt a remaining task that is on time in some travel outcome and can gain,
            or stop), every outcome is enumerated. Memoized on the full state, no bound, no pruning. */
        class BruteExpectimax
        {
        public:
            BruteExpectimax(const TinyInstance &in, std::size_t robot) : in_(in), robot_(robot)
            {
            }
            double value(unsigned subset)
            {
                return v(-1, in_.robots[robot_].ready, subset);
            }

        private:
            double leg(int loc, std::size_t j) const
            {
                return loc < 0 ? in_.rt(robot_, j) : in_.tt(static_cast<std::size_t>(loc), j);
            }
            double v(int loc, double t, unsigned remaining)
            {
                std::uint64_t tb;
                std::memcpy(&tb, &t, sizeof tb);
                const Key key{tb, (static_cast<std::uint64_t>(loc + 1) << 32) | remaining};
                const auto it = memo_.find(key);
                if (it != memo_.end())
                    return it->second;
                double best = 0.0;
                for (std::size_t j = 0; j < in_.tasks.size(); ++j)
                {
                    if (!(remaining >> j & 1u))
                        continue;
                    const TinyTask &task = in_.tasks[j];
                    const double p = in_.p[robot_][j];
                    bool anyOnTime = false;
                    double q = 0.0;
                    const unsigned rest = remaining & ~(1u << j);
                    for (const auto &o : in_.outcomes)
                    {
                        const double arrival = t + o.second * leg(loc, j);
                        const double start = std::max(task.release, arrival);
                        if (start + task.duration <= task.deadline)
                        {
                            anyOnTime = true;
                            q += o.first * (p * (task.utility + v(static_cast<int>(j), start + task.duration, rest)) +
                                            (1.0 - p) * v(static_cast<int>(j), start + task.failDuration, rest));
                        }
                        else
                            q += o.first * v(static_cast<int>(j), arrival, rest);
                    }
                    if (anyOnTime && p * task.utility > 0.0)
                        best = std::max(best, q);
                }
                memo_.emplace(key, best);
                return best;
            }
            const TinyInstance &in_;
            std::size_t robot_;
            struct Key
            {
                std::uint64_t time, rest;
                bool operator==(const Key &o) const
                {
                    return time == o.time && rest == o.rest;
                }
            };
            struct KeyHash
            {
                std::size_t operator()(const Key &k) const
                {
                    auto mix = [](std::uint64_t x) {  // splitmix64 finaliser
                        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
                        x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
                        return x ^ (x >> 31);
                    };
                    return static_cast<std::size_t>(mix(k.time ^ mix(k.rest)));
                }
            };
            std::unordered_map<Key, double, KeyHash> memo_;
        };

        /** The partition objective by enumeration: max over all (n+1)^m assignments of tasks to a robot or to
            nobody of the sum of the robots' brute-force values. */
        inline double brutePartitionValue(const TinyInstance &in)
        {
            const std::size_t n = in.robots.size(), m = in.tasks.size();
            std::vector<std::vector<double>> value(n, std::vector<double>(std::size_t{1} << m));
            for (std::size_t i = 0; i < n; ++i)
            {
                BruteExpectimax brute(in, i);
                for (unsigned s = 0; s < (1u << m); ++s)
                    value[i][s] = brute.value(s);
            }
            double best = 0.0;
            std::vector<std::size_t> owner(m, 0);  // 0 = nobody, else robot + 1
            while (true)
            {
                std::vector<unsigned> sets(n, 0u);
                for (std::size_t j = 0; j < m; ++j)
                    if (owner[j] > 0)
                        sets[owner[j] - 1] |= 1u << j;
                double total = 0.0;
                for (std::size_t i = 0; i < n; ++i)
                    total += value[i][sets[i]];
                best = std::max(best, total);
                std::size_t k = 0;
                while (k < m && ++owner[k] > n)
                    owner[k++] = 0;
                if (k == m)
                    break;
            }
            return best;
        }
    }  // namespace test
}  // namespace fleet

#endif
