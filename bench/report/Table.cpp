#include "bench/report/Table.h"

#include <cmath>
#include <map>
#include <algorithm>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "core/MetricTable.h"

namespace fleet
{
    namespace
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();

        /** Continued fraction of I_x(a, b) (the even/odd terms d_2m, d_2m+1), evaluated by modified Lentz. */
        double betaContinuedFraction(double a, double b, double x)
        {
            const double tiny = 1e-300;
            double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
            d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
            double f = d;
            for (int m = 1; m <= 10000; ++m)
            {
                const double even = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
                const double odd = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
                for (const double coefficient : {even, odd})
                {
                    d = 1.0 + coefficient * d;
                    d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
                    c = 1.0 + coefficient / c;
                    c = std::fabs(c) < tiny ? tiny : c;
                    f *= c * d;
                }
                if (std::fabs(c * d - 1.0) < 1e-16)
                    break;
            }
            return f;
        }

        std::string fixed(double v, int decimals)
        {
            std::ostringstream s;
            s << std::fixed << std::setprecision(decimals) << v;
            std::string text = s.str();
            // A value that rounds to zero prints as 0, not -0 (-0.004 at one decimal is "0.0").
            if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos)
                text.erase(0, 1);
            return text;
        }
    }  // namespace

    double incompleteBeta(double a, double b, double x)
    {
        if (x <= 0.0)
            return 0.0;
        if (x >= 1.0)
            return 1.0;
        // The fraction converges fast for x < (a + 1) / (a + b + 2); use the symmetry I_x(a,b) = 1 - I_1-x(b,a)
        // beyond.
        if (x > (a + 1.0) / (a + b + 2.0))
            return 1.0 - incompleteBeta(b, a, 1.0 - x);
        const double logFront =
            std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
        return std::exp(logFront) / a * betaContinuedFraction(a, b, x);
    }

    double studentTCdf(double t, double dof)
    {
        // P(|T| > |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2)
        const double tail = 0.5 * incompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
        return t >= 0 ? 1.0 - tail : tail;
    }

    double studentTQuantile(double p, double dof)
    {
        if (!(p > 0.0 && p < 1.0) || !(dof > 0.0))
            return nan;
        if (p < 0.5)
            return -studentTQuantile(1.0 - p, dof);
        double lo = 0.0, hi = 1.0;
        while (studentTCdf(hi, dof) < p && hi < 1e12)
            hi *= 2.0;
        for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (studentTCdf(mid, dof) < p ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }

    Summary summarize(const std::vector<double> &values)
    {
        Summary s;
        s.n = static_cast<int>(values.size());
        if (s.n == 0)
            return {0, nan, nan, nan, nan};
        double sum = 0.0;
        for (double v : values)
            sum += v;
        s.mean = sum / s.n;
        if (s.n < 2)
        {
            s.sd = s.lo = s.hi = nan;
            return s;
        }
        double squares = 0.0;  // two-pass: no cancellation from sum of squares minus square of sums
        for (double v : values)
            squares += (v - s.mean) * (v - s.mean);
        s.sd = std::sqrt(squares / (s.n - 1));
        const double half = studentTQuantile(0.975, s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
        s.lo = s.mean - half;
        s.hi = s.mean + half;
        return s;
    }

    Summary summarizeCount(const std::vector<double> &values)
    {
        Summary s = summarize(values);
        if (s.n < 2)
            return s;
        constexpr int resamples = 10000;
        std::mt19937_64 rng(20260917ull);  // fixed: the same data give the same interval
        const auto n = static_cast<std::uint64_t>(values.size());
        std::vector<double> means(resamples);
        for (double &m : means)
        {
            double sum = 0.0;
            for (std::uint64_t k = 0; k < n; ++k)
                sum += values[static_cast<std::size_t>(rng() % n)];  // rng() % n: bias below n / 2^64
            m = sum / static_cast<double>(n);
        }
        std::sort(means.begin(), means.end());
        s.lo = means[static_cast<std::size_t>(std::floor(0.025 * (resamples - 1)))];
        s.hi = means[static_cast<std::size_t>(std::ceil(0.975 * (resamples - 1)))];
        return s;
    }

    std::string formatCell(const Summary &s, int decimals)
    {
        if (s.n == 0)
            return "-";
        if (s.n < 2)
            return fixed(s.mean, decimals) + " ± n/a";
        return fixed(s.mean, decimals) + " ± " + fixed(s.sd, decimals) + " [" + fixed(s.lo, decimals) + ", " +
               fixed(s.hi, decimals) + "]";
    }

    std::vector<MetricSamples> tableRows(const std::vector<std::string> &policies,
                                         const std::vector<BenchmarkRun> &runs, bool timing)
    {
        using Get = std::function<bool(const BenchmarkRun &, double &)>;
        struct Row
        {
            MetricSamples samples;
            Get get;
        };
        auto metricRow = [](const MetricDefinition &d)
        {
            return Row{{d.tableLabel, d.key, d.unit, d.tableDecimals, d.type == MetricType::Integer, {}},
                       [&d](const BenchmarkRun &r, double &v) { return v = d.value(r.metrics), d.present(r.metrics); }};
        };
        auto runRow = [](MetricSamples samples, double (*of)(const BenchmarkRun &)) {
            return Row{std::move(samples),
                       [of](const BenchmarkRun &r, double &v) { return v = of(r), std::isfinite(v); }};
        };
        // The reproducible metrics of the table, the figures of the benchmark itself, then wall-clock metrics.
        std::vector<Row> rows;
        for (const MetricDefinition &d : metricTable())
            if (!d.tableLabel.empty() && d.reproducible)
                rows.push_back(metricRow(d));
        rows.push_back(runRow({"Offline optimum", "offline_optimum", "expected utility", 1, false, {}},
                              [](const BenchmarkRun &r) { return r.offlineOptimum; }));
        rows.push_back(runRow(
            {"Fraction of optimum", "fraction_of_optimum", "expected utility served / offline optimum", 3, false, {}},
            [](const BenchmarkRun &r) { return r.fractionOfOptimum(); }));
        for (const MetricDefinition &d : metricTable())
            if (!d.tableLabel.empty() && !d.reproducible && timing)
                rows.push_back(metricRow(d));
        std::vector<MetricSamples> out;
        for (Row &row : rows)
        {
            row.samples.perPolicy.assign(policies.size(), {});
            for (std::size_t p = 0; p < policies.size(); ++p)
                for (const BenchmarkRun &r : runs)
                {
                    double v = 0.0;
                    if (r.policy == policies[p] && r.status == RunStatus::Completed && row.get(r, v))
                        row.samples.perPolicy[p].push_back(v);
                }
            out.push_back(std::move(row.samples));
        }
        return out;
    }

    std::string markdownTable(const std::vector<std::string> &policies, const std::vector<MetricSamples> &rows,
                              const std::vector<int> &runsPerPolicy)
    {
        std::ostringstream out;
        out << "| Metric |";
        for (const auto &p : policies)
            out << ' ' << p << " |";
        out << "\n| --- |";
        for (std::size_t p = 0; p < policies.size(); ++p)
            out << " --- |";
        out << '\n';
        for (const MetricSamples &row : rows)
        {
            out << "| " << row.label << " |";
            for (std::size_t p = 0; p < policies.size(); ++p)
            {
                const Summary s = row.count ? summarizeCount(row.perPolicy[p]) : summarize(row.perPolicy[p]);
                out << ' ' << formatCell(s, row.decimals);
                if (p < runsPerPolicy.size() && s.n < runsPerPolicy[p])
                    out << " (n=" << s.n << ')';
                out << " |";
            }
            out << '\n';
        }
        return out.str();
    }

    std::string optimumHeadroom(const std::vector<BenchmarkRun> &runs)
    {
        std::map<int, std::pair<double, double>> episodes;  // episode -> (optimum, every task served)
        for (const BenchmarkRun &r : runs)
            if (std::isfinite(r.offlineOptimum) && std::isfinite(r.everyTaskExpectedUtility))
                episodes[r.episode] = {r.offlineOptimum, r.everyTaskExpectedUtility};
        if (episodes.empty())
            return "";
        int below = 0;
        std::vector<double> ratios;
        for (const auto &[episode, values] : episodes)
        {
            below += values.first < values.second - 1e-9 * values.second ? 1 : 0;
            if (values.second > 0)
                ratios.push_back(values.first / values.second);
        }
        std::ostringstream out;
        out << "\nOffline optimum below \"every task served\" (sum of p_j u_j over all tasks) in " << below << " of "
            << episodes.size() << " episodes";
        if (!ratios.empty())
            out << "; optimum / every task served: " << formatCell(summarize(ratios), 3);
        out << ".\n";
        return out.str();
    }

    std::string pairedUtilityDifferences(const std::vector<std::string> &policies,
                                         const std::vector<BenchmarkRun> &runs, const std::string &baseline)
    {
        if (std::find(policies.begin(), policies.end(), baseline) == policies.end())
            return "";
        std::map<int, double> base;
        for (const BenchmarkRun &r : runs)
            if (r.policy == baseline && r.status == RunStatus::Completed)
                base[r.episode] = r.metrics.totalUtility;
        std::ostringstream out;
        for (const std::string &p : policies)
        {
            if (p == baseline)
                continue;
            std::vector<double> diffs;
            int higher = 0, equal = 0;
            for (const BenchmarkRun &r : runs)
            {
                const auto b = base.find(r.episode);
                if (r.policy != p || r.status != RunStatus::Completed || b == base.end())
                    continue;
                diffs.push_back(r.metrics.totalUtility - b->second);
                higher += diffs.back() > 0 ? 1 : 0;
                equal += diffs.back() == 0 ? 1 : 0;
            }
            if (diffs.empty())
                continue;
            out << "- " << p << ": " << formatCell(summarize(diffs), 1) << " (n=" << diffs.size() << ", higher in "
                << higher << ", equal in " << equal << ")\n";
        }
        const std::string lines = out.str();
        return lines.empty() ? ""
                             : "\nTotal utility minus " + baseline +
                                   "'s on the same episode (mean ± sd [95% interval]):\n" + lines;
    }

    std::string benchmarkTable(const std::string &title, const std::vector<std::string> &policies,
                               const std::vector<BenchmarkRun> &runs, bool timing)
    {
        std::vector<int> perPolicy(policies.size(), 0), crashed(policies.size(), 0), timedOut(policies.size(), 0);
        for (const BenchmarkRun &r : runs)
            for (std::size_t p = 0; p < policies.size(); ++p)
                if (r.policy == policies[p])
                {
                    ++perPolicy[p];
                    crashed[p] += r.status == RunStatus::Crashed ? 1 : 0;
                    timedOut[p] += r.status == RunStatus::TimedOut ? 1 : 0;
                }
        std::ostringstream out;
        out << title << "\n\n" << markdownTable(policies, tableRows(policies, runs, timing), perPolicy);
        out << "\nCells: mean ± sample standard deviation [95% confidence interval of the mean: Student t with "
               "n-1 degrees of freedom; for counts (integer rows) the percentile bootstrap of 10,000 resamples, "
               "which never leaves the observed range]; Finish step over the episodes that resolved every task.\n";
        out << optimumHeadroom(runs);
        for (const char *baseline : {"greedy", "greedy-feasible"})
            out << pairedUtilityDifferences(policies, runs, baseline);
        for (std::size_t p = 0; p < policies.size(); ++p)
            if (crashed[p] + timedOut[p] > 0)
                out << "\n"
                    << policies[p] << ": " << crashed[p] << " crashed and " << timedOut[p] << " timed out of "
                    << perPolicy[p] << " runs (not in the table).\n";
        return out.str();
    }
}  // namespace fleet
