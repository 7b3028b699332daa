vh_module(io PUBLIC vh::world vh::motion PRIVATE PkgConfig::OIIO)
