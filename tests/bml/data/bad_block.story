# An inline block without an id: an error at its line, before anything runs.
at 0: ava, bml <bml><head id="h1" lexeme="NOD"/></bml>
