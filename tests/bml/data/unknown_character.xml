<bml id="b1" characterId="avva"><head id="h1" lexeme="NOD"/></bml>
