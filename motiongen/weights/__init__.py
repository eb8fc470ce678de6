"""Shipped checkpoints: genmm.pt (the exemplar bank of the default generator), wgan-gp.pt, vrnn.pt and the
evaluation extractor; see MODELS.md."""
