# A scenario with nothing in it: comments only.
