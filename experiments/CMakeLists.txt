# pb_experiments
