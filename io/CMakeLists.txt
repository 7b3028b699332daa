# TinyGLTF: Debian ships it as a shared library (the implementation compiled in).
find_package(TinyGLTF REQUIRED)
vh_module(io PUBLIC vh::world vh::motion vh::attention vh::planner PRIVATE PkgConfig::OIIO TinyGLTF::TinyGLTF)
