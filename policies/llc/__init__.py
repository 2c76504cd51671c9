"""The learned locomotion controller: training environment, rewards, curriculum, training."""
