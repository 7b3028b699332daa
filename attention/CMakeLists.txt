vh_module(attention PUBLIC vh::world)
