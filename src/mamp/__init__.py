"""mamp: reproduction package of Salimi Lafmejani's dissertation.

"Decentralized Motion Planning for Autonomous Multi-Agent Systems: Multi-Segment
Manipulators and Mobile Robot Collectives", Arizona State University.

Each dissertation section is a study folder (``mamp.consensus`` for Section 2.1, ...);
``mamp.repro`` holds the machinery shared by all of them (paths, results I/O, claims,
figure style, provenance).
"""

__version__ = "0.2.0"  # follows the releases in CHANGELOG.md
