#include "allocation/qlearning/QLearner.h"

#include <cmath>

namespace fleet
{
    namespace qlearning
    {
        double QLearner::discount(double elapsed) const
        {
            return std::pow(params_.gamma, elapsed);
        }

        double QLearner::target(const QTable &table, const Transition &t) const
        {
            if (t.terminal)
                return t.reward;
            return t.reward + discount(t.elapsed) * table.maxValue(t.next);
        }

        double QLearner::update(QTable &table, const Transition &t) const
        {
            const double error = target(table, t) - table.value(t.state, t.action);
            table.setValue(t.state, t.action, table.value(t.state, t.action) + params_.alpha * error);
            table.addVisit(t.state);
            return error;
        }

        double QLearner::epsilon(int episode, int episodes) const
        {
            const double decayEpisodes = params_.epsilonDecay * episodes;
            if (decayEpisodes <= 0.0 || episode >= decayEpisodes)
                return params_.epsilonEnd;
            const double f = episode / decayEpisodes;
            return params_.epsilonStart + (params_.epsilonEnd - params_.epsilonStart) * f;
        }
    }  // namespace qlearning
}  // namespace fleet
