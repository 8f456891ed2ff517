"""Kinematic models shared by several studies (the unicycle of Sec. 3.2-3.6)."""
