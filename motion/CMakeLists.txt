vh_module(motion PUBLIC vh::par vh::world glm::glm PRIVATE vh::data Recast Detour DetourCrowd
          PRIVATE_INCLUDES /usr/include/recastnavigation)
