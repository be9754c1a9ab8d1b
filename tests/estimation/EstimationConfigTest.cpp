// The `estimation:` section: defaults, every key read, and bad input rejected with the field named.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/Error.h"
#include "tests/support/TestData.h"
#include "estimation/EstimationConfig.h"

namespace
{
    using namespace fleet::estimation;

    EstimationConfig parse(const std::string &yaml)
    {
        return fromYaml(YAML::Load(yaml), "test.yaml");
    }

    // The error message of parsing \e yaml (empty when it parses).
    std::string errorOf(const std::string &yaml)
    {
        try
        {
            parse(yaml);
        }
        catch (const fleet::InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(EstimationConfig, MissingSectionGivesTheDefaults)
{
    const EstimationConfig c = fromYaml(YAML::Node(), "x");
    EXPECT_EQ(c.mode, EstimationMode::Gated);
    EXPECT_EQ(c.beams, 36);
    EXPECT_EQ(c.paperInterval, 4);
    EXPECT_EQ(c.paperBeams, 3);
    EXPECT_NO_THROW(validate(c, "x"));
}

TEST(EstimationConfig, ReadsEveryKey)
{
    const EstimationConfig c = parse(R"(
mode: paper
initial_covariance: [0.04, 0.05, 0.01]
gps: {interval: 5, sigma: 0.3}
lidar:
  beams: 72
  max_range: 20
  min_range: 0.5
  sigma_hit: 0.1
  lambda_short: 0.2
  weights: {hit: 0.5, short: 0.05, max: 0.05, rand: 0.5}
paper: {interval: 8, beams: 2, r_lidar: 2.0, eta: 0.3}
gated: {interval: 3, beams: 5, gate: 9.0, corner_margin: 0.1, min_incidence: 0.3, max_second_order: 0.5}
recovery: {enabled: false, gps_nis: 20, gps_fixes: 3, lidar_scans: 5, heading_variance: 0.02}
)");
    EXPECT_FALSE(c.recovery);
    EXPECT_DOUBLE_EQ(c.recoveryGpsNis, 20.0);
    EXPECT_EQ(c.recoveryScans, 5);
    EXPECT_EQ(c.recoveryGpsFixes, 3);
    EXPECT_DOUBLE_EQ(c.recoveryHeadingVariance, 0.02);
    EXPECT_EQ(c.mode, EstimationMode::Paper);
    EXPECT_DOUBLE_EQ(c.initialCovariance(1, 1), 0.05);
    EXPECT_EQ(c.gpsInterval, 5);
    EXPECT_DOUBLE_EQ(c.gpsSigma, 0.3);
    EXPECT_EQ(c.beams, 72);
    EXPECT_DOUBLE_EQ(c.beam.maxRange, 20.0);
    EXPECT_DOUBLE_EQ(c.minRange, 0.5);
    EXPECT_DOUBLE_EQ(c.beam.sigmaHit, 0.1);
    EXPECT_DOUBLE_EQ(c.beam.lambdaShort, 0.2);
    EXPECT_DOUBLE_EQ(c.beam.zRand, 0.5);
    EXPECT_EQ(c.paperInterval, 8);
    EXPECT_EQ(c.paperBeams, 2);
    EXPECT_DOUBLE_EQ(c.paperRLidar, 2.0);
    EXPECT_DOUBLE_EQ(c.paperEta, 0.3);
    EXPECT_EQ(c.gatedInterval, 3);
    EXPECT_EQ(c.gatedBeams, 5);
    EXPECT_DOUBLE_EQ(c.gatedRLidar, 0.01);  // follows sigma_hit^2 when not given
    EXPECT_DOUBLE_EQ(c.gatedGate, 9.0);
    EXPECT_DOUBLE_EQ(c.cornerMargin, 0.1);
    EXPECT_DOUBLE_EQ(c.minIncidence, 0.3);
    EXPECT_DOUBLE_EQ(c.maxSecondOrder, 0.5);
    // A full 3x3 covariance, row-major.
    const EstimationConfig full = parse("initial_covariance: [0.04, 0.01, 0, 0.01, 0.04, 0, 0, 0, 0.01]");
    EXPECT_DOUBLE_EQ(full.initialCovariance(0, 1), 0.01);
}

TEST(EstimationConfig, BadInputNamesTheField)
{
    const struct
    {
        const char *yaml;
        const char *field;
    } cases[] = {
        {"mode: kalman", "estimation.mode"},
        {"lidar: {beams: 0}", "estimation.lidar.beams"},
        {"lidar: {beams: -3}", "estimation.lidar.beams"},
        {"lidar: {max_range: 0}", "estimation.lidar.max_range"},
        {"lidar: {max_range: -5}", "estimation.lidar.max_range"},
        {"lidar: {sigma_hit: -0.2}", "estimation.lidar.sigma_hit"},
        {"lidar: {weights: {short: -0.1}}", "estimation.lidar.weights.short"},
        {"lidar: {weights: {hit: 0, short: 0, max: 0, rand: 0}}", "estimation.lidar.weights"},
        {"lidar: {min_range: 30}", "estimation.lidar.min_range"},
        {"gps: {sigma: -1}", "estimation.gps.sigma"},
        {"gps: {sigma: 0}", "estimation.gps.sigma"},
        {"gps: {interval: 0}", "estimation.gps.interval"},
        {"paper: {eta: 1.5}", "estimation.paper.eta"},
        {"paper: {eta: 0}", "estimation.paper.eta"},
        {"paper: {r_lidar: -1}", "estimation.paper.r_lidar"},
        {"gated: {r_lidar: 0}", "estimation.gated.r_lidar"},
        {"gated: {max_second_order: 0}", "estimation.gated.max_second_order"},
        {"gated: {beams: 0}", "estimation.gated.beams"},
        {"initial_covariance: [0.1, -0.1, 0.1]", "estimation.initial_covariance"},
        {"initial_covariance: [1, 2, 0, 2, 1, 0, 0, 0, 1]", "estimation.initial_covariance"},    // indefinite
        {"initial_covariance: [1, 0.5, 0, 0, 1, 0, 0, 0, 1]", "estimation.initial_covariance"},  // asymmetric
        {"initial_covariance: [1, 2]", "estimation.initial_covariance"},
        {"gps: {sigma: abc}", "estimation.gps.sigma"},
        {"lidar: {beams: 2.5}", "estimation.lidar.beams"},
        {"lidar: {beam: 36}", "estimation.lidar.beam"},  // unknown key (typo)
        {"gsp: {sigma: 1}", "estimation.gsp"},
        {"recovery: {enabled: maybe}", "estimation.recovery.enabled"},
        {"recovery: {lidar_scans: 0}", "estimation.recovery.lidar_scans"},
        {"recovery: {gps_fixes: 0}", "estimation.recovery.gps_fixes"},
    };
    for (const auto &c : cases)
    {
        const std::string message = errorOf(c.yaml);
        EXPECT_NE(message.find(c.field), std::string::npos) << c.yaml << " -> '" << message << "'";
        EXPECT_NE(message.find("test.yaml"), std::string::npos) << message;
    }
}

TEST(EstimationConfig, ModeNamesRoundTrip)
{
    for (EstimationMode m : {EstimationMode::Off, EstimationMode::DeadReckoning, EstimationMode::Gps,
                             EstimationMode::Paper, EstimationMode::Gated})
        EXPECT_EQ(parseMode(modeName(m), "--estimation"), m);
    EXPECT_THROW(parseMode("GATED", "--estimation"), fleet::InputError);
}

TEST(EstimationConfig, ErrorsAreLocatedAsFileLineField)
{
    EXPECT_EQ(errorOf("gps:\n  interval: 2\n  sigma: -1\n"),
              "test.yaml:3: estimation.gps.sigma: must be a number in (0, 1e+06], got -1");
    EXPECT_EQ(errorOf("mode: kalman"),
              "test.yaml:1: estimation.mode: expected one of off, dead-reckoning, gps, paper, gated, got 'kalman'");
    EXPECT_EQ(errorOf("lidar:\n  beams: 2.5\n"), "test.yaml:2: estimation.lidar.beams: expected an integer, got '2.5'");
    EXPECT_EQ(errorOf("gps: {sigma: 1}\nlidar:\n  beam: 36\n"),
              "test.yaml:3: estimation.lidar.beam: unknown field (known: beams, max_range, min_range, sigma_hit, "
              "lambda_short, weights)");
    // min_range against the default max_range (20): reported where min_range is set.
    EXPECT_EQ(errorOf("gated: {gate: 9}\nlidar: {min_range: 30}\n"),
              "test.yaml:2: estimation.lidar.min_range: must be below lidar.max_range");
    // All four weights zero: reported at the weights mapping.
    fleet::test::expectInputError([] { parse("lidar:\n  weights: {hit: 0, short: 0, max: 0, rand: 0}\n"); },
                                  {"test.yaml:2: estimation.lidar.weights: at least one weight must be positive"});
}

TEST(EstimationConfig, WrongYamlTypesAreInputErrors)
{
    // A list, mapping or scalar where another YAML type is expected: an InputError naming file, line and field,
    // never an internal error.
    EXPECT_EQ(errorOf("mode: [gated]"),
              "test.yaml:1: estimation.mode: expected one of off, dead-reckoning, gps, paper, gated, got a list");
    EXPECT_EQ(errorOf("mode: {name: gated}"),
              "test.yaml:1: estimation.mode: expected one of off, dead-reckoning, gps, paper, gated, got a mapping");
    EXPECT_EQ(errorOf("gps: 5"), "test.yaml:1: estimation.gps: expected a mapping, got '5'");
    EXPECT_EQ(errorOf("gps: {sigma: [1]}"), "test.yaml:1: estimation.gps.sigma: expected a number, got a list");
    EXPECT_EQ(errorOf("gps: {interval: {every: 2}}"),
              "test.yaml:1: estimation.gps.interval: expected an integer, got a mapping");
    EXPECT_EQ(errorOf("initial_covariance: 0.1"),
              "test.yaml:1: estimation.initial_covariance: expected a list of numbers, got '0.1'");
    EXPECT_EQ(errorOf("initial_covariance: [0.1, [0.1], 0.1]"),
              "test.yaml:1: estimation.initial_covariance[1]: expected a number, got a list");
    EXPECT_EQ(errorOf("recovery: {enabled: [true]}"),
              "test.yaml:1: estimation.recovery.enabled: expected true or false, got a list");
    EXPECT_EQ(errorOf("lidar: {weights: [1, 2]}"),
              "test.yaml:1: estimation.lidar.weights: expected a mapping, got a list");
    EXPECT_EQ(errorOf("[gated]"), "test.yaml:1: estimation: expected a mapping, got a list");
    EXPECT_EQ(errorOf("mode: gated"), "");
}
