#pragma once
// The development corpus's scene: a small flat with a kitchen, a living room,
// a bedroom and a bathroom, holding the objects that household task steps,
// room-to-room directions and REPL commands name. Two mugs and two fridge
// shelves are there on purpose, so "the mug" and "the shelf" must be asked
// about. Rooms, halls and stairs are places (data/lexicon.json), not objects.
#include <string>
#include <vector>

#include "vh/world/world.h"

namespace vh::parser::corpus {

inline world::ObjectDesc item(std::string name, std::string category, glm::vec3 pos, glm::vec3 size,
                              std::vector<std::string> adjectives = {}, std::vector<std::string> synonyms = {},
                              std::uint32_t flags = 0) {
  world::ObjectDesc d;
  d.name = std::move(name);
  d.category = std::move(category);
  d.position = pos;
  d.shape.size = size;
  d.adjectives = std::move(adjectives);
  d.synonyms = std::move(synonyms);
  d.flags = flags;
  return d;
}

inline world::SceneDesc scene() {
  using namespace world;
  constexpr std::uint32_t kSmall = kMovable | kGraspable;
  const glm::vec3 tiny{0.1f, 0.1f, 0.1f};
  SceneDesc s;
  s.name = "corpus";
  auto& o = s.objects;
  // Kitchen, around x = 5.
  o.push_back(item("fridge", "fridge", {6.0f, 0.0f, 8.0f}, {0.8f, 1.8f, 0.7f}, {"white", "tall"}, {"refrigerator"},
                   kContainer));
  o.push_back(item("top_shelf", "shelf", {6.0f, 1.3f, 8.0f}, {0.7f, 0.02f, 0.6f}, {"top", "upper"}, {}, kSupport));
  o.push_back(item("bottom_shelf", "shelf", {6.0f, 0.4f, 8.0f}, {0.7f, 0.02f, 0.6f}, {"bottom", "lower"}, {},
                   kSupport));
  o.push_back(item("potato", "potato", {6.0f, 0.42f, 8.0f}, tiny, {"brown"}, {}, kSmall));
  o.push_back(item("egg", "egg", {5.8f, 1.32f, 8.0f}, tiny, {"white"}, {}, kSmall));
  o.push_back(item("lettuce", "lettuce", {6.2f, 1.32f, 8.0f}, tiny, {"green"}, {}, kSmall));
  o.push_back(item("counter", "counter", {5.0f, 0.0f, 6.0f}, {2.0f, 0.9f, 0.6f}, {"marble"},
                   {"countertop", "worktop", "kitchen counter"}, kSupport));
  o.push_back(item("sink", "sink", {7.0f, 0.0f, 6.0f}, {0.6f, 0.9f, 0.5f}, {"steel"}, {"basin"}, kContainer));
  o.push_back(item("stove", "stove", {4.0f, 0.0f, 8.0f}, {0.8f, 0.9f, 0.6f}, {"black"}, {"cooker", "range", "oven"},
                   kSupport));
  o.push_back(item("microwave", "microwave", {4.4f, 0.9f, 6.0f}, {0.5f, 0.3f, 0.4f}, {"silver"}, {}, kContainer));
  o.push_back(item("pan", "pan", {4.0f, 0.9f, 8.0f}, {0.3f, 0.05f, 0.3f}, {"black"}, {"skillet", "frying pan"}, kSmall));
  o.push_back(item("pot", "pot", {4.2f, 0.9f, 8.2f}, {0.25f, 0.2f, 0.25f}, {"big"}, {"saucepan"}, kSmall));
  o.push_back(item("kettle", "kettle", {5.6f, 0.9f, 6.0f}, {0.2f, 0.25f, 0.2f}, {"electric"}, {}, kSmall));
  o.push_back(item("knife", "knife", {5.2f, 0.9f, 6.0f}, tiny, {"sharp"}, {}, kSmall));
  o.push_back(item("apple", "apple", {4.9f, 0.9f, 6.0f}, tiny, {"red"}, {}, kSmall));
  o.push_back(item("tomato", "tomato", {4.8f, 0.9f, 6.1f}, tiny, {"ripe"}, {}, kSmall));
  o.push_back(item("bread", "bread", {5.4f, 0.9f, 6.1f}, {0.3f, 0.1f, 0.1f}, {"fresh"}, {"loaf"}, kSmall));
  o.push_back(item("red_mug", "mug", {4.6f, 0.9f, 5.9f}, tiny, {"red"}, {"coffee mug"}, kSmall));
  o.push_back(item("blue_mug", "mug", {4.7f, 0.9f, 6.2f}, tiny, {"blue"}, {"coffee mug"}, kSmall));
  o.push_back(item("bowl", "bowl", {5.8f, 0.9f, 6.1f}, tiny, {"empty"}, {}, kSmall));
  o.push_back(item("cabinet", "cabinet", {6.0f, 1.5f, 5.8f}, {1.0f, 0.6f, 0.4f}, {"wooden"}, {"cupboard"}, kContainer));
  o.push_back(item("drawer", "drawer", {5.0f, 0.6f, 5.8f}, {0.5f, 0.2f, 0.5f}, {"top"}, {}, kContainer));
  o.push_back(item("trash_can", "trash can", {7.6f, 0.0f, 7.0f}, {0.4f, 0.6f, 0.4f}, {"grey"},
                   {"bin", "trash", "garbage can", "dustbin", "garbage"}, kContainer));
  o.push_back(item("toaster", "toaster", {5.9f, 0.9f, 5.9f}, {0.3f, 0.2f, 0.2f}, {"chrome"}, {}, 0));
  o.push_back(item("coffee_machine", "coffee machine", {4.2f, 0.9f, 6.0f}, {0.3f, 0.4f, 0.3f}, {},
                   {"coffee maker"}, 0));
  o.push_back(item("sponge", "sponge", {7.0f, 0.9f, 6.3f}, tiny, {"yellow"}, {}, kSmall));
  // Dining area, around x = 2, z = 4.
  o.push_back(item("dining_table", "table", {2.0f, 0.0f, 4.0f}, {1.6f, 0.75f, 0.9f}, {"wooden", "dining"},
                   {"dinner table"}, kSupport));
  o.push_back(item("chair", "chair", {2.0f, 0.0f, 5.0f}, {0.5f, 0.9f, 0.5f}, {"wooden"}, {"seat"}, kSupport));
  o.push_back(item("cup", "cup", {1.8f, 0.75f, 4.0f}, tiny, {"white"}, {"glass"}, kSmall));
  o.push_back(item("plate", "plate", {2.2f, 0.75f, 4.0f}, {0.25f, 0.02f, 0.25f}, {"white"}, {"dish"}, kSmall));
  o.push_back(item("spoon", "spoon", {2.4f, 0.75f, 4.1f}, tiny, {"silver"}, {}, kSmall));
  o.push_back(item("fork", "fork", {2.5f, 0.75f, 4.1f}, tiny, {"silver"}, {}, kSmall));
  o.push_back(item("vase", "vase", {2.0f, 0.75f, 3.8f}, {0.15f, 0.3f, 0.15f}, {"glass"}, {}, kSmall));
  // Living room, around x = -4.
  o.push_back(item("sofa", "sofa", {-4.0f, 0.0f, 4.0f}, {2.0f, 0.8f, 0.9f}, {"grey"}, {"couch", "settee"}, kSupport));
  o.push_back(item("pillow", "pillow", {-4.5f, 0.8f, 4.0f}, {0.4f, 0.1f, 0.4f}, {"soft"}, {"cushion"}, kSmall));
  o.push_back(item("coffee_table", "coffee table", {-4.0f, 0.0f, 2.8f}, {1.0f, 0.45f, 0.6f}, {"low"}, {}, kSupport));
  o.push_back(item("book", "book", {-4.2f, 0.45f, 2.8f}, {0.2f, 0.04f, 0.15f}, {"old"}, {"novel"}, kSmall));
  o.push_back(item("remote", "remote", {-3.8f, 0.45f, 2.8f}, tiny, {"black"}, {"remote control", "controller"},
                   kSmall));
  o.push_back(item("newspaper", "newspaper", {-3.6f, 0.45f, 2.9f}, {0.3f, 0.02f, 0.2f}, {}, {"paper"}, kSmall));
  o.push_back(item("tv", "television", {-4.0f, 0.5f, 1.0f}, {1.2f, 0.7f, 0.1f}, {"big"}, {"tv", "screen"}, 0));
  auto lamp = item("lamp", "lamp", {-5.5f, 0.0f, 4.5f}, {0.3f, 1.6f, 0.3f}, {"tall", "floor"}, {"light"});
  lamp.state = ObjectState{"power", {"off", "on"}, "off"};
  o.push_back(lamp);
  o.push_back(item("rug", "rug", {-4.0f, 0.0f, 3.5f}, {2.5f, 0.01f, 1.8f}, {"welcome", "red"}, {"mat", "carpet"}, 0));
  o.push_back(item("painting", "painting", {-6.0f, 1.5f, 3.0f}, {0.05f, 0.8f, 1.0f}, {"large"}, {"picture"}, 0));
  o.push_back(item("plant", "plant", {-6.0f, 0.0f, 5.5f}, {0.5f, 1.0f, 0.5f}, {"green", "potted"}, {"houseplant"},
                   kMovable));
  o.push_back(item("bookshelf", "bookshelf", {-6.0f, 0.0f, 1.5f}, {0.4f, 1.8f, 1.0f}, {"tall"}, {"bookcase"},
                   kSupport));
  o.push_back(item("window", "window", {-2.0f, 1.0f, 6.0f}, {1.2f, 1.2f, 0.05f}, {"big"}, {}, 0));
  o.push_back(item("ball", "ball", {-2.5f, 0.0f, 2.0f}, {0.22f, 0.22f, 0.22f}, {"red", "round"}, {}, kSmall));
  o.push_back(item("box", "box", {-2.8f, 0.0f, 1.0f}, {0.4f, 0.3f, 0.4f}, {"cardboard"}, {"carton"},
                   kMovable | kContainer));
  // Bedroom, around z = -5; bathroom, around x = 5, z = -5.
  o.push_back(item("bed", "bed", {-4.0f, 0.0f, -5.0f}, {1.6f, 0.5f, 2.0f}, {"double"}, {}, kSupport));
  o.push_back(item("desk", "desk", {-1.5f, 0.0f, -6.0f}, {1.2f, 0.75f, 0.6f}, {"white"}, {"writing desk"}, kSupport));
  o.push_back(item("laptop", "laptop", {-1.5f, 0.75f, -6.0f}, {0.35f, 0.03f, 0.25f}, {"grey"}, {"computer"}, kSmall));
  o.push_back(item("alarm_clock", "alarm clock", {-2.9f, 0.5f, -5.5f}, tiny, {}, {"clock"}, kSmall));
  o.push_back(item("dresser", "dresser", {-5.5f, 0.0f, -6.5f}, {1.0f, 1.0f, 0.5f}, {"brown"}, {"chest of drawers"},
                   kSupport));
  o.push_back(item("phone", "phone", {-1.3f, 0.75f, -5.9f}, tiny, {"black"}, {"cellphone", "cell phone"}, kSmall));
  o.push_back(item("keys", "keys", {-5.4f, 1.0f, -6.5f}, tiny, {"metal"}, {"key"}, kSmall));
  o.push_back(item("toilet", "toilet", {6.0f, 0.0f, -6.0f}, {0.4f, 0.8f, 0.7f}, {"white"}, {}, 0));
  o.push_back(item("bathtub", "bathtub", {4.0f, 0.0f, -6.5f}, {1.6f, 0.6f, 0.8f}, {"white"}, {"tub", "bath"},
                   kContainer));
  o.push_back(item("towel", "towel", {5.0f, 1.2f, -7.0f}, {0.5f, 0.05f, 0.3f}, {"blue"}, {}, kSmall));
  o.push_back(item("soap", "soap", {6.5f, 0.9f, -5.0f}, tiny, {"green"}, {}, kSmall));
  o.push_back(item("mirror", "mirror", {6.5f, 1.5f, -4.5f}, {0.6f, 0.8f, 0.05f}, {"round"}, {}, 0));
  o.push_back(item("door", "door", {0.0f, 0.0f, -8.0f}, {1.0f, 2.1f, 0.1f}, {"front", "wooden"}, {}, 0));
  o.push_back(item("basket", "basket", {3.0f, 0.0f, -5.0f}, {0.5f, 0.5f, 0.5f}, {"laundry"}, {}, kMovable | kContainer));
  world::AgentDesc ava;
  ava.name = "ava";
  ava.position = {0.0f, 0.0f, 0.0f};
  world::AgentDesc ben;
  ben.name = "ben";
  ben.position = {2.0f, 0.0f, 0.0f};
  s.agents = {ava, ben};
  return s;
}

}  // namespace vh::parser::corpus
