#include "simulation.hpp"

namespace ink::game {

MoveIntent HeldKeys::intent() const {
    MoveIntent m;
    m.move.y = (is_down(ScriptKey::W) ? 1.0f : 0.0f) - (is_down(ScriptKey::S) ? 1.0f : 0.0f);
    m.move.x = (is_down(ScriptKey::D) ? 1.0f : 0.0f) - (is_down(ScriptKey::A) ? 1.0f : 0.0f);
    m.run = is_down(ScriptKey::Shift);
    m.jump = is_down(ScriptKey::Space);
    return m;
}

Simulation::Simulation(const LevelGeometry& level, const ControllerSettings& settings,
                       double step_seconds)
    : m_world(std::make_unique<CollisionWorld>(level.vertices, level.indices)),
      m_player(std::make_unique<CharacterController>(*m_world, settings, level.spawn,
                                                     level.spawn_yaw_deg)),
      m_step(step_seconds) {}

void Simulation::set_script(std::vector<ScriptEvent> events) {
    m_events = std::move(events);
    m_next = 0;
    m_scripted = true;
    m_quit_at.reset();
    for (const ScriptEvent& e : m_events) {
        if (e.action == ScriptAction::Quit) {
            m_quit_at = e.time;
            break;
        }
    }
}

double Simulation::time() const {
    return static_cast<double>(m_steps) * m_step;
}

std::vector<ScriptEvent> Simulation::apply_due_events() {
    std::vector<ScriptEvent> window; // and view keys: the game's
    const double now = time();
    while (m_next < m_events.size() && m_events[m_next].time <= now) {
        const ScriptEvent& e = m_events[m_next++];
        switch (e.action) {
        case ScriptAction::Press:
        case ScriptAction::Release:
            if (!is_view_key(e.key)) {
                m_keys.down[static_cast<std::size_t>(e.key)] = e.action == ScriptAction::Press;
            } else if (e.action == ScriptAction::Press) {
                window.push_back(e);
            }
            break;
        case ScriptAction::Look:
            m_player->look(e.a, e.b);
            break;
        case ScriptAction::Quit:
            break;
        case ScriptAction::Resize:
        case ScriptAction::Minimize:
        case ScriptAction::Restore:
            window.push_back(e);
            break;
        }
    }
    return window;
}

void Simulation::step() {
    m_player->step(m_keys.intent(), static_cast<float>(m_step));
    ++m_steps;
    if (m_trace) {
        m_trace->row(time(), m_player->state());
    }
}

bool Simulation::script_finished() const {
    if (!m_scripted) {
        return false;
    }
    const double now = time();
    if (m_quit_at) {
        return now >= *m_quit_at;
    }
    return m_events.empty() || now > m_events.back().time;
}

Result<void> Simulation::finish() {
    if (m_trace) {
        return m_trace->close();
    }
    return {};
}

} // namespace ink::game
