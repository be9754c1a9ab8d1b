// `fleet train-rl`: trains the Q-learning dispatch baseline on seeds disjoint from the evaluation seeds and
// writes the table that `--policy rl` loads (docs/rl.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "allocation/policies/Policy.h"
#include "allocation/policies/RlTraining.h"
#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/Parse.h"
#include "bench/cli/ScenarioOptions.h"
#include "core/Error.h"

namespace fleet
{
    namespace
    {
        /** Development seeds are 1..1000, report seeds 1001 and up; training starts far above both. */
        constexpr long long kFirstTrainingSeed = 1000000;
        /** The held-out evaluation runs on report seeds by default. */
        constexpr long long kFirstReportSeed = 1001;

        double seconds(std::chrono::steady_clock::time_point since)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        }

        struct Summary
        {
            double mean{0.0}, sd{0.0};
        };

        Summary summarise(const std::vector<double> &v)
        {
            Summary s;
            if (v.empty())
                return s;
            for (double x : v)
                s.mean += x / static_cast<double>(v.size());
            for (double x : v)
                s.sd += (x - s.mean) * (x - s.mean);
            s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0.0;
            return s;
        }

        /** Held-out check: the trained table, an untrained one (Q = 0) and greedy on seeds first..first+n-1. */
        void evaluate(const Scenario &scenario, const cli::ScenarioOptions &so, const qlearning::QTable &trained, int n,
                      long long first)
        {
            auto trainedTable = std::make_shared<qlearning::QTable>(trained);
            auto zeroTable = std::make_shared<qlearning::QTable>(trained.encoding());
            std::vector<double> uTrained, uZero, uGreedy, cTrained, cZero, cGreedy;
            long long unknown = 0, decisions = 0;
            for (long long seed = first; seed < first + n; ++seed)
            {
                const World world = buildWorld(scenario, static_cast<std::uint64_t>(seed));
                EpisodeOptions options;
                options.record = false;
                options.localizer = so.localizer(world);
                RlPolicy a(trainedTable), b(zeroTable);
                auto greedy = makePolicy("greedy", world);
                const EpisodeMetrics ma = runEpisode(world, a, options).metrics;
                const EpisodeMetrics mb = runEpisode(world, b, options).metrics;
                const EpisodeMetrics mg = runEpisode(world, *greedy, options).metrics;
                uTrained.push_back(ma.totalUtility);
                uZero.push_back(mb.totalUtility);
                uGreedy.push_back(mg.totalUtility);
                cTrained.push_back(ma.tasksCompleted);
                cZero.push_back(mb.tasksCompleted);
                cGreedy.push_back(mg.tasksCompleted);
                for (const RlDecision &d : a.decisions())
                    unknown += d.knownState ? 0 : 1;
                decisions += static_cast<long long>(a.decisions().size());
            }
            auto line = [](const char *name, const std::vector<double> &u, const std::vector<double> &c)
            {
                const Summary su = summarise(u), sc = summarise(c);
                std::fprintf(stderr, "  %-22s utility %7.1f +- %5.1f   tasks %4.2f +- %4.2f\n", name, su.mean, su.sd,
                             sc.mean, sc.sd);
            };
            std::fprintf(stderr, "train-rl: held-out evaluation on seeds %lld..%lld (epsilon 0, mean +- sd):\n", first,
                         first + n - 1);
            line("rl (trained table)", uTrained, cTrained);
            line("rl (untrained, Q = 0)", uZero, cZero);
            line("greedy", uGreedy, cGreedy);
            // Paired over the same seeds: the difference trained - greedy per episode.
            std::vector<double> diff;
            int wins = 0, losses = 0;
            for (std::size_t k = 0; k < uTrained.size(); ++k)
            {
                diff.push_back(uTrained[k] - uGreedy[k]);
                wins += diff.back() > 0 ? 1 : 0;
                losses += diff.back() < 0 ? 1 : 0;
            }
            const Summary sd = summarise(diff);
            std::fprintf(stderr,
                         "  paired utility difference rl - greedy: %.1f (standard error %.1f); rl better on %d, "
                         "worse on %d, equal on %d seeds\n",
                         sd.mean, sd.sd / std::sqrt(static_cast<double>(diff.size())), wins, losses,
                         static_cast<int>(diff.size()) - wins - losses);
            std::fprintf(stderr, "  trained rl met %lld of %lld decision states never visited in training\n", unknown,
                         decisions);
        }

        int trainRlCommand(const std::vector<std::string> &args)
        {
            CLI::App app("Train the Q-learning dispatch baseline (paper §IV) and write its table (docs/rl.md).",
                         "fleet train-rl");
            cli::ScenarioOptions so;
            so.add(app);
            qlearning::TrainingSettings ts;
            long long seed = kFirstTrainingSeed;
            std::string output = "q_table.txt";
            int evaluateEpisodes = 0;
            app.add_option("--episodes", ts.episodes, "training episodes (the fixed budget)")
                ->capture_default_str()
                ->check(CLI::Range(1, 100000000));
            app.add_option("--seed", seed, "world seed of the first training episode (>= 1000000)")
                ->capture_default_str();
            app.add_option("--output", output, "Q-table file to write")->capture_default_str();
            app.add_option("--alpha", ts.learning.alpha, "learning rate")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--gamma", ts.learning.gamma, "discount per second of decision time")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--epsilon-start", ts.learning.epsilonStart, "exploration at the first episode")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--epsilon-end", ts.learning.epsilonEnd, "exploration after the decay")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--epsilon-decay", ts.learning.epsilonDecay, "fraction of the episodes epsilon decays over")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--move-cost", ts.rewards.moveCost, "reward subtracted per path move")
                ->capture_default_str()
                ->check(CLI::NonNegativeNumber);
            app.add_option("--infeasible-penalty", ts.rewards.infeasiblePenalty,
                           "reward subtracted for choosing a task whose window is already missed")
                ->capture_default_str()
                ->check(CLI::NonNegativeNumber);
            app.add_option("--top-k", ts.encoding.topK, "candidate tasks in the state")->capture_default_str();
            app.add_option("--zones-x", ts.encoding.zonesX, "zone columns")->capture_default_str();
            app.add_option("--zones-y", ts.encoding.zonesY, "zone rows")->capture_default_str();
            app.add_option("--evaluate", evaluateEpisodes,
                           "afterwards, compare the table with an untrained one and greedy on N seeds from "
                           "--evaluate-seed")
                ->check(CLI::Range(0, 100000));
            long long evaluateSeed = kFirstReportSeed;
            app.add_option("--evaluate-seed", evaluateSeed,
                           "first seed of --evaluate (default: the report seeds 1001..; below 1000000)")
                ->capture_default_str()
                ->check(CLI::Range(1LL, kFirstTrainingSeed - 1));
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            const cli::OutputFile outputFile(output, "--output");  // checked before training
            if (seed < kFirstTrainingSeed)
                throw InputError("--seed", "training seeds start at " + std::to_string(kFirstTrainingSeed) +
                                               " or above, so they stay disjoint from the evaluation seeds 1..N");
            if (evaluateSeed + evaluateEpisodes > kFirstTrainingSeed)
                throw InputError("--evaluate", "the evaluation seeds reach the training seeds (1000000 and up)");
            ts.firstSeed = static_cast<std::uint64_t>(seed);
            ts.encoding.validate("--top-k/--zones-x/--zones-y");
            if (so.estimation.empty())
                ts.localization = "truth";  // the default: dispatch only sees the robot's cell, and this is faster
            else
            {
                ts.localization = so.estimation;
                ts.localizer = [&so](const World &w) { return so.localizer(w); };
            }
            const Scenario scenario = so.load();

            std::fprintf(stderr,
                         "train-rl: scenario %s, %d episodes on seeds %llu..%llu, |S| = %lld, |A| = %d, alpha %g, "
                         "gamma %g/s, epsilon %g -> %g over %g of the episodes, localization %s\n",
                         scenario.name.c_str(), ts.episodes, static_cast<unsigned long long>(ts.firstSeed),
                         static_cast<unsigned long long>(ts.firstSeed + ts.episodes - 1),
                         static_cast<long long>(ts.encoding.stateCount()), ts.encoding.actionCount(), ts.learning.alpha,
                         ts.learning.gamma, ts.learning.epsilonStart, ts.learning.epsilonEnd, ts.learning.epsilonDecay,
                         ts.localization.c_str());
            const auto begin = std::chrono::steady_clock::now();
            const int every = std::max(1, ts.episodes / 10);
            double windowUtility = 0.0;
            qlearning::TrainingReport report;
            const qlearning::QTable table = qlearning::train(
                scenario, ts, report,
                [&](int k, double eps, const EpisodeResult &r)
                {
                    windowUtility += r.metrics.totalUtility;
                    if ((k + 1) % every == 0 || k + 1 == ts.episodes)
                    {
                        const int n = (k % every) + 1;
                        std::fprintf(stderr,
                                     "train-rl: episode %d/%d  epsilon %.3f  mean utility (last %d) %.1f  %.1f s\n",
                                     k + 1, ts.episodes, eps, n, windowUtility / n, seconds(begin));
                        windowUtility = 0.0;
                    }
                });
            const double wall = seconds(begin);
            std::ostringstream text;
            table.write(text);
            outputFile.write(text.str());
            std::fprintf(stderr,
                         "train-rl: budget %d episodes, %lld steps, %lld decisions (%lld explored), %lld updates, "
                         "%.1f s wall-clock; %lld states visited; wrote %s\n",
                         report.episodes, report.steps, report.decisions, report.explored, report.updates, wall,
                         static_cast<long long>(table.visitedStates()), output.c_str());
            if (evaluateEpisodes > 0)
                evaluate(scenario, so, table, evaluateEpisodes, evaluateSeed);
            return 0;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(train_rl, "train-rl", "train the Q-learning baseline and write its table (--policy rl)",
                           trainRlCommand);
}  // namespace fleet
