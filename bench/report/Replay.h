#ifndef FLEET_BENCH_REPORT_REPLAY_
#define FLEET_BENCH_REPORT_REPLAY_

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/Episode.h"
#include "core/World.h"

namespace fleet
{
    /** \brief The region partition drawn under a replay (one region id per cell, -1 where blocked). */
    struct ReplayRegions
    {
        std::vector<int> regionOfCell;  ///< row-major, the planning grid's size
    };

    /** \brief Collects what `fleet run --replay` animates while an episode runs: feed it every TraceRow (from
        EpisodeOptions::trace), then write() the file once the episode is over. Poses, beliefs and covariance
        ellipses are kept every \e stride steps, with the stride chosen so that robots x frames stays under
        \e maxSamples (smooth playback interpolates between frames); contacts and task services are kept at
        every step. LiDAR rays are kept for the first \e rayRobots robots (EpisodeOptions::traceScans must be
        on for them). */
    class ReplayRecorder
    {
    public:
        ReplayRecorder(const World &world, int maxSteps, int rayRobots = 4, std::size_t maxSamples = 2000000);

        /** \brief Records one robot at one step (rows of one step arrive robot by robot, steps in order). */
        void record(const TraceRow &row);

        /** \brief Writes the self-contained HTML viewer (docs/replay.md) of the recorded episode. Throws
            InputError naming \e path when it cannot be written. */
        void write(const std::string &path, const EpisodeResult &result, const std::string &title,
                   const ReplayRegions *regions = nullptr) const;

        int stride() const
        {
            return stride_;
        }

    private:
        struct Contact
        {
            double time;
            int a, b;  ///< robots; b = -1 for an obstacle contact
            double x, y;
        };

        void recordContacts(int step);

        const World &world_;
        int robots_;
        int stride_;
        int rayRobots_;
        std::vector<std::int16_t> frames_;      ///< per frame, per robot: kFields values
        std::vector<std::vector<float>> rays_;  ///< per frame: for robots < rayRobots_, count then x, y pairs
        std::vector<double> frameTimes_;
        std::vector<Contact> contacts_;
        std::vector<Pose> stepPoses_;      ///< truth of the current step, for robot-robot contacts
        std::set<std::size_t> inContact_;  ///< robot pairs (a * robots + b) in contact after the last step
        std::vector<double> serviceStart_, serviceEnd_;
        std::vector<int> servedBy_;
        int lastStep_{-1};
        int rowsInStep_{0};
    };
}  // namespace fleet

#endif
