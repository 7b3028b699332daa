vh_module(world PUBLIC vh::par glm::glm
          PRIVATE vh::data embree tinyobjloader::tinyobjloader Recast Detour DetourCrowd
          PRIVATE_INCLUDES /usr/include/recastnavigation)
