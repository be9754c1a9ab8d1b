#ifndef FLEET_CORE_SCENARIO_
#define FLEET_CORE_SCENARIO_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Pose.h"
#include "core/Task.h"
#include "core/WarehouseGenerator.h"
#include "core/io/LorrProblem.h"
#include "core/io/MapIO.h"

namespace fleet
{
    enum class FootprintShape
    {
        Disc,
        Box
    };

    /** \brief Robot limits of eq. (7) and the robot's size. Lengths in cells, times in seconds. */
    struct RobotLimits
    {
        double vMax{1.0};           ///< |v| <= v_max (cells/s)
        double omegaMax{2.0};       ///< |omega| <= omega_max (rad/s)
        double radius{0.4};         ///< r_rob: inflation radius of eq. (2) and the disc footprint's radius
        double deltaMin{0.8};       ///< minimum robot-robot separation of eq. (19)
        double nominalSpeed{0.65};  ///< speed the travel times tau assume (cells/s)
        FootprintShape footprint{FootprintShape::Disc};
        double boxLength{0.8};  ///< box footprint along the heading
        double boxWidth{0.6};   ///< box footprint across the heading
    };

    /** \brief The proportional waypoint controller of §III-F. */
    struct ControllerGains
    {
        double kV{1.0};                 ///< v = k_v |w - x|
        double kOmega{2.5};             ///< omega = k_omega alpha
        double waypointTolerance{0.1};  ///< switch to the next waypoint within this distance (cells)
        double arrivalTolerance{0.1};   ///< service may start within this distance of the task cell centre
        bool headingScaling{true};      ///< v *= max(0, cos alpha): no driving away while turning (false = paper)
        double headingGate{0.1};        ///< |alpha| above this (rad): turn in place, v = 0 (pi = never, the paper)
        bool straightRunSpeed{true};    ///< v from the distance to the end of the straight run, not the next cell
        /** \brief Steer at the point this far (cells) ahead on the line from the previous waypoint to the next
            one, not at the waypoint itself, until the waypoint is that close: a robot that left a turn off its
            new line returns to the line within about this distance instead of closing the offset only at the
            waypoint (0 = steer at the waypoint, the paper). */
        double lineLookahead{0.75};
    };

    /** \brief Actuation noise: the executed control is (v + N(0, sigma_v^2), omega + N(0, sigma_omega^2)). */
    struct ActuationNoise
    {
        double sigmaV{0.03};
        double sigmaOmega{0.03};
    };

    /** \brief Generator of tasks: locations uniform over reachable free cells of the planning grid, values
        uniform over the given [min, max] ranges. The deadline is the earliest finish some robot can achieve
        (from its start, at the nominal speed) plus a slack, so that at least one robot can meet every window. */
    struct TaskGeneratorParams
    {
        int count{6};
        double releaseMin{0.0}, releaseMax{30.0};
        double durationMin{2.0}, durationMax{5.0};
        double utilityMin{10.0}, utilityMax{70.0};
        double successMin{0.7}, successMax{1.0};
        double slackMin{10.0}, slackMax{50.0};
        bool avoidSpawnZone{true};
    };

    /** \brief A named set of cell rectangles task locations can be drawn from (`tasks.zones`). */
    struct TaskZone
    {
        std::string name;
        std::vector<CellRect> rects;
    };

    /** \brief Lifelong tasks (`tasks.stream`): tasks keep arriving for \e horizon simulated seconds, which is also
        the episode's length; each becomes known to the policies at its release. Arrivals are a Poisson process
        (\e rate per second), a list of release times, or, with a League of Robot Runners problem, the problem's
        task file revealed in order. Locations, durations, utilities, success probabilities and deadlines are drawn
        as by TaskGeneratorParams, from the world's task generator. */
    struct TaskStream
    {
        bool enabled{false};
        double horizon{0.0};               ///< episode length and end of the arrivals (s)
        double rate{0.0};                  ///< Poisson arrivals per second (0: releaseTimes or the LoRR file)
        std::vector<double> releaseTimes;  ///< given release times, sorted
        std::vector<TaskZone> zones;       ///< draw locations from these zones' cells (empty: every free cell)
    };

    /** \brief Where the map comes from: a file (MovingAI, ROS YAML, ASCII) or the warehouse generator. */
    struct MapSource
    {
        std::string file;  ///< empty: generate
        WarehouseParams generator;
        /** A League of Robot Runners problem (`map.lorr`): its map is \e file, its agents the robot starts and its
            task file the task stream. */
        std::shared_ptr<const LorrProblem> lorr;
        UnknownSpace unknown{UnknownSpace::Occupied};  ///< `map.unknown`: a ROS map's unknown cells
        /** `map.cell_size`: a ROS map planned and simulated in cells of this many metres, each a whole number of
            the image's pixels (coarsenGrid()); 0 keeps the image's resolution. */
        double cellSize{0.0};
        int cellFactor{1};  ///< image pixels per side of a cell (cell_size / resolution)
    };

    /** \brief The scenario's map as the episode uses it: the file read with `map.unknown` and, with
        `map.cell_size`, coarsened to cells of that size (\e info, if given, then holds the cell size as its
        resolution). */
    OccupancyGrid readScenarioMap(const MapSource &map, MapInfo *info = nullptr);

    /** \brief The unit of the scenario's lengths and speeds (`units`): cells, or, on a metric (ROS) map, metres,
        converted to cells once when the scenario is read. */
    struct ScenarioUnits
    {
        bool metres{false};
        double metresPerCell{1.0};             ///< the map's resolution with metres, else 1
        std::vector<std::string> conversions;  ///< "radius 0.2 m = 4 cells", one per field given in metres
    };

    /** \brief Everything an episode needs, as read from a scenario YAML (see docs/scenario.md). */
    struct Scenario
    {
        std::string name{"unnamed"};
        std::string source;  ///< file it was read from ("<embedded default>" for the built-in one)
        MapSource map;
        int robotCount{4};
        std::vector<Pose> robotStarts;  ///< given starts (then robotCount = size), else drawn per seed
        std::vector<Task> tasks;        ///< given tasks, else generated per seed
        /** "file:line: robots.starts[i]" and "file:line: tasks.list[j].location" of the given starts and tasks,
            for the errors the world reports (empty for a scenario built in code). */
        std::vector<std::string> startFields, taskFields;
        ScenarioUnits units;
        TaskGeneratorParams taskGenerator;
        bool revealAtRelease{false};  ///< tasks become known to the policy only at their release time
        TaskStream stream;            ///< lifelong tasks instead of a fixed list (stream.enabled)
        RobotLimits limits;
        ControllerGains controller;
        ActuationNoise noise;
        double dt{0.1};
        int maxSteps{1000};
        std::uint64_t seed{1};
        YAML::Node estimation;  ///< the `estimation:` section, read by the estimation library
        YAML::Node policy;      ///< the `policy:` section, options read by the policies
    };

    /** \brief Reads a scenario file; relative map paths are resolved against the file's folder. Throws
        InputError naming the file, line and field. */
    Scenario loadScenario(const std::string &path);
    /** \brief Parses scenario YAML text; \e name is used in error messages, \e baseDir for relative paths. */
    Scenario parseScenario(const std::string &yamlText, const std::string &name, const std::string &baseDir);
    /** \brief One line on the scenario's map when it is metric (a ROS map): its resolution, origin and size, how
        many unknown cells were made occupied or free, and the scenario's lengths converted ("map room.yaml:
        0.05 m/cell, ...; radius 0.2 m = 4 cells; ..."); empty for other maps. Reads the map. */
    std::string describeMap(const Scenario &scenario);

    /** \brief The default scenario compiled into fleet (data/default.yaml). */
    Scenario defaultScenario();
    /** \brief The text of data/default.yaml as compiled in. */
    const std::string &defaultScenarioText();
}  // namespace fleet

#endif
