"""Experts that produce demonstrations: scripted MPE controllers, a MAPF planner, saved SB3 policies."""

from edrd_sb3.experts.base import Expert
from edrd_sb3.experts.mpe_controllers import CommunicationExpert, SpreadExpert
from edrd_sb3.sb3.policy_expert import SB3PolicyExpert

__all__ = ["CommunicationExpert", "Expert", "SB3PolicyExpert", "SpreadExpert"]
