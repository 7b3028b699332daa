vh_module(motion PUBLIC vh::par vh::world glm::glm PRIVATE vh::data)
