<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="empty1" characterId="ava"/>
