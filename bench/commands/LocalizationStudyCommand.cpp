// `fleet localization-study`: closed-loop episodes of one policy under each localization mode over many seeds,
// summarised as a Markdown table of position/heading RMSE and NEES.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "allocation/policies/Policy.h"
#include "bench/cli/Command.h"
#include "bench/cli/Progress.h"
#include "bench/cli/Parse.h"
#include "bench/cli/ScenarioOptions.h"
#include "core/Episode.h"
#include "core/Error.h"
#include "estimation/Ekf.h"
#include "estimation/EstimationConfig.h"

namespace fleet
{
    namespace
    {
        /** Per-mode samples, one entry per episode. */
        struct ModeSamples
        {
            std::string mode;
            std::vector<double> positionRmse, headingRmse, meanNees, below95, tasks, obstacleHits;
            int failed{0};
        };

        double mean(const std::vector<double> &v)
        {
            double s = 0.0;
            for (double x : v)
                s += x;
            return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
        }

        /** Half-width of the normal-approximation 95 % confidence interval of the mean. */
        double ci95(const std::vector<double> &v)
        {
            if (v.size() < 2)
                return std::nan("");
            const double m = mean(v);
            double ss = 0.0;
            for (double x : v)
                ss += (x - m) * (x - m);
            return 1.96 * std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
        }

        double median(std::vector<double> v)
        {
            if (v.empty())
                return std::nan("");
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        }

        std::string fmt(double value, int digits)
        {
            if (!std::isfinite(value))
                return "n/a";
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.*f", digits, value);
            return buf;
        }

        std::vector<std::string> splitModes(const std::string &list)
        {
            std::vector<std::string> out;
            std::stringstream in(list);
            std::string item;
            while (std::getline(in, item, ','))
            {
                estimation::parseMode(item, "--modes");  // validates
                out.push_back(item);
            }
            if (out.empty())
                throw InputError("--modes", "give at least one mode");
            return out;
        }

        /** Runs one episode under \e mode and appends its metrics to \e samples. */
        void runOne(const Scenario &scenario, cli::ScenarioOptions options, const std::string &mode, std::uint64_t seed,
                    const std::string &policy, ModeSamples &samples)
        {
            const World world = buildWorld(scenario, seed);
            auto coordinator = makePolicy(policy, world, PolicyOptions{});
            options.estimation = mode;
            EpisodeOptions episode;
            episode.localizer = options.localizer(world);
            episode.record = false;
            // Fraction of robot-steps whose NEES lies below the chi^2(3) 95 % point (0.95 when consistent).
            long below = 0, counted = 0;
            episode.trace = [&](const TraceRow &row)
            {
                try
                {
                    below += estimation::nees(row.belief, row.truth) <= 7.815 ? 1 : 0;
                    ++counted;
                }
                catch (const RuntimeFailure &)
                {
                }
            };
            try
            {
                const EpisodeResult r = runEpisode(world, *coordinator, episode);
                samples.positionRmse.push_back(r.metrics.positionRmse);
                samples.headingRmse.push_back(r.metrics.headingRmse);
                samples.meanNees.push_back(r.metrics.meanNees);
                samples.below95.push_back(counted > 0 ? static_cast<double>(below) / counted : std::nan(""));
                samples.tasks.push_back(r.metrics.tasksCompleted);
                samples.obstacleHits.push_back(r.metrics.obstacleHits);
            }
            catch (const RuntimeFailure &e)
            {
                ++samples.failed;
                std::cerr << "fleet localization-study: " << mode << " seed " << seed << " failed: " << e.what()
                          << '\n';
            }
        }

        void printTable(std::ostream &out, const std::vector<ModeSamples> &all, const Scenario &scenario, int seeds,
                        std::uint64_t first, const std::string &policy)
        {
            out << "Localization study: scenario " << scenario.name << ", policy " << policy << ", seeds " << first
                << ".." << first + static_cast<std::uint64_t>(seeds) - 1 << " (" << seeds << " episodes per mode, dt "
                << scenario.dt << " s, sigma_v " << scenario.noise.sigmaV << ", sigma_omega "
                << scenario.noise.sigmaOmega << ")\n\n";
            out << "| mode | position RMSE (cells) | heading RMSE (rad) | mean NEES (mean over episodes) | "
                   "mean NEES (median) | NEES <= 7.815 | tasks completed | obstacle hits | failed |\n";
            out << "|---|---|---|---|---|---|---|---|---|\n";
            for (const ModeSamples &m : all)
            {
                const bool filter = m.mode != "off";
                out << "| " << m.mode << " | " << fmt(mean(m.positionRmse), 3) << " ± " << fmt(ci95(m.positionRmse), 3)
                    << " | " << fmt(mean(m.headingRmse), 3) << " ± " << fmt(ci95(m.headingRmse), 3) << " | "
                    << (filter ? fmt(mean(m.meanNees), 2) + " ± " + fmt(ci95(m.meanNees), 2) : "n/a") << " | "
                    << (filter ? fmt(median(m.meanNees), 2) : "n/a") << " | "
                    << (filter ? fmt(100.0 * mean(m.below95), 1) + " %" : "n/a") << " | " << fmt(mean(m.tasks), 2)
                    << " | " << fmt(mean(m.obstacleHits), 1) << " | " << m.failed << " |\n";
            }
            out << "\n± is the 95 % confidence half-width over episodes. A consistent filter has mean NEES 3 and 95 % "
                   "of robot-steps with NEES <= 7.815 (chi^2(3)); obstacle hits are reverted steps, whose blocked "
                   "translation the odometry reports to the filter.\n";
        }

        int localizationStudyCommand(const std::vector<std::string> &args)
        {
            CLI::App app("Compare localization modes over many seeded episodes: position/heading RMSE and NEES.",
                         "fleet localization-study");
            cli::ScenarioOptions scenarioOptions;
            scenarioOptions.add(app);
            int seeds = 20;
            long long firstSeed = 1;
            std::string modes = "dead-reckoning,gps,paper,gated", policy = "greedy";
            app.add_option("--seeds", seeds, "episodes per mode (seeds first-seed, first-seed+1, ...)")
                ->check(CLI::Range(1, 100000))
                ->capture_default_str();
            app.add_option("--first-seed", firstSeed, "first episode seed")
                ->check(CLI::NonNegativeNumber)
                ->capture_default_str();
            app.add_option("--modes", modes, "comma-separated modes: off, dead-reckoning, gps, paper, gated")
                ->capture_default_str();
            app.add_option("--policy", policy, "policy: " + policyNames())->capture_default_str();
            bool quiet = false;
            app.add_flag("--quiet", quiet, "no progress line on stderr");
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            if (!scenarioOptions.estimation.empty())
                throw InputError("--estimation", "localization-study runs every mode of --modes; drop --estimation");
            const std::vector<std::string> modeList = splitModes(modes);
            const Scenario scenario = scenarioOptions.load();
            const std::uint64_t first = static_cast<std::uint64_t>(firstSeed);
            std::vector<ModeSamples> all;
            cli::Progress progress("fleet localization-study", modeList.size() * static_cast<std::size_t>(seeds),
                                   "episodes", quiet);
            for (const std::string &mode : modeList)
            {
                ModeSamples samples;
                samples.mode = mode;
                for (int i = 0; i < seeds; ++i)
                {
                    runOne(scenario, scenarioOptions, mode, first + static_cast<std::uint64_t>(i), policy, samples);
                    progress.update(all.size() * static_cast<std::size_t>(seeds) + static_cast<std::size_t>(i) + 1);
                }
                all.push_back(std::move(samples));
            }
            progress.finish();
            printTable(std::cout, all, scenario, seeds, first, policy);
            return 0;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(localizationStudy, "localization-study",
                           "position RMSE and NEES of dead reckoning, GPS-only, paper and gated over seeds (Markdown)",
                           localizationStudyCommand);
}  // namespace fleet
