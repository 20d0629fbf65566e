"""Animations of episodes: flown now or replayed from a kept log (see :mod:`.animate`)."""
