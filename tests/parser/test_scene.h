#pragma once
// A small scene like the default one, built in code so the parser tests do not
// depend on the scene file format: table with a red and a blue cup on it,
// shelf with keys, chair, lamp (power), ball, crossing light (light), cabinet,
// door; agents ava and ben.
#include <string>
#include <vector>

#include "vh/world/world.h"

namespace vh::parser::testing {

inline world::ObjectDesc object(std::string name, std::string category, glm::vec3 pos, glm::vec3 size,
                                std::vector<std::string> adjectives = {}, std::vector<std::string> synonyms = {}) {
  world::ObjectDesc d;
  d.name = std::move(name);
  d.category = std::move(category);
  d.position = pos;
  d.shape.size = size;
  d.adjectives = std::move(adjectives);
  d.synonyms = std::move(synonyms);
  return d;
}

inline world::SceneDesc test_scene() {
  world::SceneDesc s;
  s.name = "test";
  s.objects.push_back(object("table", "table", {0.0f, 0.0f, 3.0f}, {1.2f, 0.75f, 0.8f}, {"wooden"}, {"desk"}));
  auto red = object("red_cup", "cup", {-0.2f, 0.75f, 3.0f}, {0.08f, 0.1f, 0.08f}, {"red", "small"}, {"mug"});
  red.flags = world::kMovable | world::kGraspable;
  s.objects.push_back(red);
  auto blue = object("blue_cup", "cup", {0.2f, 0.75f, 3.0f}, {0.08f, 0.1f, 0.08f}, {"blue", "small"}, {"mug"});
  blue.flags = world::kMovable | world::kGraspable;
  s.objects.push_back(blue);
  s.objects.push_back(object("shelf", "shelf", {3.0f, 0.0f, 0.0f}, {1.0f, 1.2f, 0.4f}, {"tall"}));
  auto keys = object("keys", "keys", {3.0f, 1.2f, 0.0f}, {0.08f, 0.02f, 0.05f}, {"metal"}, {"key"});
  keys.flags = world::kMovable | world::kGraspable;
  s.objects.push_back(keys);
  s.objects.push_back(object("chair", "chair", {-2.0f, 0.0f, 2.0f}, {0.5f, 0.9f, 0.5f}, {"wooden"}, {"seat"}));
  auto lamp = object("lamp", "lamp", {-3.0f, 0.0f, 0.0f}, {0.3f, 1.5f, 0.3f}, {"tall"}, {"light"});
  lamp.state = world::ObjectState{"power", {"off", "on"}, "off"};
  s.objects.push_back(lamp);
  auto ball = object("ball", "ball", {1.0f, 0.0f, 1.0f}, {0.22f, 0.22f, 0.22f}, {"red", "round"});
  ball.flags = world::kMovable | world::kGraspable;
  s.objects.push_back(ball);
  auto light = object("crossing_light", "traffic light", {0.0f, 0.0f, 8.0f}, {0.3f, 2.5f, 0.3f}, {}, {"light", "signal"});
  light.state = world::ObjectState{"light", {"green", "yellow", "red"}, "red"};
  s.objects.push_back(light);
  s.objects.push_back(object("cabinet", "cabinet", {2.0f, 0.0f, 4.0f}, {0.8f, 1.0f, 0.5f}, {"white"}, {"cupboard"}));
  s.objects.push_back(object("door", "door", {0.0f, 0.0f, -4.0f}, {1.0f, 2.1f, 0.1f}, {"front"}));
  world::AgentDesc ava;
  ava.name = "ava";
  ava.position = {0.0f, 0.0f, 0.0f};
  world::AgentDesc ben;
  ben.name = "ben";
  ben.position = {2.0f, 0.0f, 0.0f};
  s.agents = {ava, ben};
  return s;
}

}  // namespace vh::parser::testing
