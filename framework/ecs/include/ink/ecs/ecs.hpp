#pragma once
// Umbrella header of the ECS: World, views and filters, events, Schedule.

#include <ink/ecs/entity.hpp>
#include <ink/ecs/events.hpp>
#include <ink/ecs/schedule.hpp>
#include <ink/ecs/view.hpp>
#include <ink/ecs/world.hpp>
