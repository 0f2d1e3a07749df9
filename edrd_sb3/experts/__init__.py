"""Experts that produce demonstrations: scripted MPE controllers, a MAPF planner, saved SB3 policies."""

from edrd_sb3.experts.base import Expert

__all__ = ["Expert"]
