vh_module(world PUBLIC vh::par glm::glm PRIVATE vh::data embree tinyobjloader::tinyobjloader)
