"""Shipped trained checkpoints (wgan-gp.pt, vrnn.pt); see MODELS.md."""
