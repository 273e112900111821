#pragma once
// Systems and the stages they run in. A system is any callable taking World&; inside a stage
// systems run in insertion order unless before/after constraints say otherwise. Each system
// has its own last-run tick, so ecs::changed / ecs::added filters in it mean "since I last ran".

#include <ink/core/result.hpp>
#include <ink/ecs/entity.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ink::ecs {

class World;

/// The fixed stages of a frame, in the order they run (Startup once, before the first frame).
enum class Stage : std::uint8_t {
    Startup,
    Input,
    FixedUpdate, ///< 0..n times per frame: the step count comes from the fixed-step accumulator
    Update,
    PostUpdate, ///< transform propagation
    RenderPrepare,
    Render,
};
/// Number of Stage values.
inline constexpr std::size_t STAGE_COUNT = 7;

/// snake_case name of a stage ("fixed_update").
std::string_view stage_name(Stage stage);

/// A system: plain function, lambda or object with operator()(World&).
using System = std::function<void(World&)>;

/// Ordering constraints against other systems of the same stage, by name.
struct Ordering {
    std::vector<std::string> before; ///< systems this one must run before
    std::vector<std::string> after;  ///< systems this one must run after
};
/// Ordering{.before = {names...}}.
Ordering before(std::vector<std::string> names);
/// Ordering{.after = {names...}}.
Ordering after(std::vector<std::string> names);

/// The frame's systems by stage, with their resolved order and last-run ticks.
class Schedule {
  public:
    /// Registers a system. Names are unique across the schedule (INK_CHECK). Constraints are
    /// resolved by build(); they may name systems added later.
    void add_system(Stage stage, std::string name, System system, Ordering ordering = {});

    /// Resolves the order of every stage. Fails on a name that is unknown or in another stage,
    /// and on an ordering cycle (the message lists it).
    Result<void> build();

    /// Runs the startup systems that have not run yet (each runs once). Builds first, like
    /// run_frame (INK_CHECK that the ordering is valid; build() reports why it is not).
    void run_startup(World& world);

    /// One frame: pending startup systems, input, fixed_update `fixed_steps` times, update,
    /// post_update, render_prepare, render, then World::update_events. Builds first if needed
    /// (INK_CHECK that it succeeds; call build() to get the error as a Result).
    void run_frame(World& world, int fixed_steps);

    /// Runs one stage once (tools and tests). Startup systems run here each time called.
    void run_stage(World& world, Stage stage);

    /// Names in resolved order (empty until built).
    [[nodiscard]] std::vector<std::string> order(Stage stage) const;
    /// Number of systems in all stages.
    [[nodiscard]] std::size_t size() const;
    /// Last-run tick of a system (0: never ran). INK_CHECK on an unknown name.
    [[nodiscard]] Tick last_run(std::string_view name) const;

  private:
    struct Entry {
        std::string name;
        System system;
        Ordering ordering;
        Tick last_run = 0;
        bool started = false; ///< startup systems: already ran
    };
    using StageSystems = std::vector<Entry>;

    void ensure_built();
    Result<void> build_stage(std::size_t stage);
    void run_entries(World& world, std::size_t stage, bool pending_startup_only);

    std::array<StageSystems, STAGE_COUNT> m_stages;
    std::array<std::vector<std::size_t>, STAGE_COUNT> m_order;
    bool m_built = false;
    bool m_running = false;
};

} // namespace ink::ecs
