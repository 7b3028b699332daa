vh_module(motion PUBLIC vh::par vh::world glm::glm PRIVATE vh::data Recast Detour DetourCrowd)
target_include_directories(vh_motion PRIVATE /usr/include/recastnavigation)
