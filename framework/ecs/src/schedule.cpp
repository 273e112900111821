#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/ecs/schedule.hpp>
#include <ink/ecs/world.hpp>

#include <algorithm>
#include <utility>

namespace ink::ecs {

std::string_view stage_name(Stage stage) {
    static constexpr std::array<std::string_view, STAGE_COUNT> NAMES = {
        "startup", "input", "fixed_update", "update", "post_update", "render_prepare", "render"};
    return NAMES[static_cast<std::size_t>(stage)];
}

Ordering before(std::vector<std::string> names) {
    return Ordering{std::move(names), {}};
}

Ordering after(std::vector<std::string> names) {
    return Ordering{{}, std::move(names)};
}

void Schedule::add_system(Stage stage, std::string name, System system, Ordering ordering) {
    INK_CHECK(!m_running, "add_system: not while the schedule runs");
    INK_CHECK(static_cast<bool>(system), "add_system: empty system");
    INK_CHECK(!name.empty(), "add_system: systems need a name");
    for (const StageSystems& entries : m_stages) {
        for (const Entry& entry : entries) {
            INK_CHECK(entry.name != name, "add_system: duplicate system name");
        }
    }
    m_stages[static_cast<std::size_t>(stage)].push_back(
        Entry{std::move(name), std::move(system), std::move(ordering)});
    m_built = false;
}

Result<void> Schedule::build() {
    for (std::size_t stage = 0; stage < STAGE_COUNT; ++stage) {
        INK_TRY(build_stage(stage));
    }
    m_built = true;
    return {};
}

Result<void> Schedule::build_stage(std::size_t stage) {
    const StageSystems& entries = m_stages[stage];
    const std::size_t n = entries.size();
    const std::string here(stage_name(static_cast<Stage>(stage)));
    const auto find = [&](const std::string& name, const Entry& from) -> Result<std::size_t> {
        for (std::size_t i = 0; i < n; ++i) {
            if (entries[i].name == name) {
                return i;
            }
        }
        for (std::size_t other = 0; other < STAGE_COUNT; ++other) {
            for (const Entry& entry : m_stages[other]) {
                if (entry.name == name) {
                    return error(ErrorKind::InvalidInput,
                                 "system '" + from.name + "' (" + here + ") is ordered against '" +
                                     name + "', which is in stage " +
                                     std::string(stage_name(static_cast<Stage>(other))));
                }
            }
        }
        return error(ErrorKind::InvalidInput, "system '" + from.name + "' (" + here +
                                                  ") is ordered against unknown system '" + name +
                                                  "'");
    };

    // successors[i]: systems that must run after i.
    std::vector<std::vector<std::size_t>> successors(n);
    std::vector<std::size_t> pending(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        for (const std::string& name : entries[i].ordering.before) {
            auto j = find(name, entries[i]);
            if (!j.ok()) {
                return j.error();
            }
            successors[i].push_back(*j);
            ++pending[*j];
        }
        for (const std::string& name : entries[i].ordering.after) {
            auto j = find(name, entries[i]);
            if (!j.ok()) {
                return j.error();
            }
            successors[*j].push_back(i);
            ++pending[i];
        }
    }

    // Kahn's algorithm, always taking the earliest-added ready system: unconstrained systems
    // keep insertion order.
    std::vector<std::size_t> order;
    std::vector<bool> done(n, false);
    order.reserve(n);
    while (order.size() < n) {
        std::size_t next = n;
        for (std::size_t i = 0; i < n; ++i) {
            if (!done[i] && pending[i] == 0) {
                next = i;
                break;
            }
        }
        if (next == n) {
            break; // the rest is on or behind a cycle
        }
        done[next] = true;
        order.push_back(next);
        for (std::size_t j : successors[next]) {
            --pending[j];
        }
    }
    if (order.size() < n) {
        // Walk predecessors among the stuck systems until one repeats: that is a cycle.
        std::size_t at = 0;
        while (done[at]) {
            ++at;
        }
        std::vector<std::size_t> path;
        std::vector<std::size_t> seen(n, n);
        while (seen[at] == n) {
            seen[at] = path.size();
            path.push_back(at);
            for (std::size_t p = 0; p < n; ++p) {
                if (!done[p] && std::find(successors[p].begin(), successors[p].end(), at) !=
                                    successors[p].end()) {
                    at = p;
                    break;
                }
            }
        }
        // path holds the cycle backwards from seen[at]; print it forwards from its earliest
        // added system, back to that system.
        std::vector<std::size_t> loop(path.rbegin(), path.rend() - static_cast<long>(seen[at]));
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        std::string cycle;
        for (std::size_t k : loop) {
            cycle += entries[k].name + " -> ";
        }
        cycle += entries[loop.front()].name;
        return error(ErrorKind::InvalidInput, "ordering cycle in stage " + here + ": " + cycle);
    }
    m_order[stage] = std::move(order);
    return {};
}

void Schedule::ensure_built() {
    if (m_built) {
        return;
    }
    auto built = build();
    if (!built.ok()) {
        log::error("ecs", "{}", built.error().message);
    }
    INK_CHECK(built.ok(), "schedule ordering is invalid (see the log, or call build())");
}

void Schedule::run_entries(World& world, std::size_t stage, bool pending_startup_only) {
    m_running = true;
    for (std::size_t i : m_order[stage]) {
        Entry& entry = m_stages[stage][i];
        if (pending_startup_only && entry.started) {
            continue;
        }
        entry.started = true;
        world.run_system(entry.last_run, entry.system);
    }
    m_running = false;
}

void Schedule::run_startup(World& world) {
    ensure_built();
    run_entries(world, static_cast<std::size_t>(Stage::Startup), true);
}

void Schedule::run_frame(World& world, int fixed_steps) {
    INK_CHECK(fixed_steps >= 0, "run_frame: negative fixed step count");
    ensure_built();
    run_entries(world, static_cast<std::size_t>(Stage::Startup), true);
    run_entries(world, static_cast<std::size_t>(Stage::Input), false);
    for (int step = 0; step < fixed_steps; ++step) {
        run_entries(world, static_cast<std::size_t>(Stage::FixedUpdate), false);
    }
    for (Stage stage : {Stage::Update, Stage::PostUpdate, Stage::RenderPrepare, Stage::Render}) {
        run_entries(world, static_cast<std::size_t>(stage), false);
    }
    world.update_events();
}

void Schedule::run_stage(World& world, Stage stage) {
    ensure_built();
    run_entries(world, static_cast<std::size_t>(stage), false);
}

std::vector<std::string> Schedule::order(Stage stage) const {
    std::vector<std::string> names;
    if (!m_built) {
        return names;
    }
    const auto s = static_cast<std::size_t>(stage);
    for (std::size_t i : m_order[s]) {
        names.push_back(m_stages[s][i].name);
    }
    return names;
}

std::size_t Schedule::size() const {
    std::size_t n = 0;
    for (const StageSystems& entries : m_stages) {
        n += entries.size();
    }
    return n;
}

Tick Schedule::last_run(std::string_view name) const {
    for (const StageSystems& entries : m_stages) {
        for (const Entry& entry : entries) {
            if (entry.name == name) {
                return entry.last_run;
            }
        }
    }
    INK_CHECK(false, "last_run: unknown system");
    return 0;
}

} // namespace ink::ecs
