# pugixml (Debian libpugixml-dev) reads BML blocks (src/bml_parse.cpp).
find_package(pugixml REQUIRED)
# eSpeak NG (Debian libespeak-ng-dev) gives BML speech a voice and its word timing (src/bml_speech.cpp).
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
vh_module(runtime PUBLIC vh::par vh::world vh::parser vh::motion vh::attention vh::planner vh::io
          PRIVATE vh::data pugixml::pugixml PkgConfig::ESPEAK_NG)
