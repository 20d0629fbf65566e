"""recon_v0 and its views; importing the package registers the Gymnasium ids."""

from toolkit.envs.registration import register_envs

register_envs()
