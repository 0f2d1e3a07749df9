"""Experts that produce demonstrations: scripted MPE controllers, a MAPF planner, saved SB3 policies."""

from edrd_sb3.experts.base import Expert
from edrd_sb3.experts.mpe import CommunicationExpert, SpreadExpert
from edrd_sb3.experts.sb3_policy import SB3PolicyExpert

__all__ = ["CommunicationExpert", "Expert", "SB3PolicyExpert", "SpreadExpert"]
