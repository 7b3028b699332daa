vh_module(parser PUBLIC vh::par vh::world PRIVATE vh::data wordnet)
