"""On-policy learners behind the Learner protocol: MAPPO (centralised value on the state)
and IPPO (value on the agent's own observation), sharing one PPO implementation."""
