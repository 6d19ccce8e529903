"""What rbfnav.train returns."""


class RunResult:
    """A finished training run.

    metrics: dict of numpy arrays, one entry per epoch (metrics.csv's columns: learning_steps,
        simulation_steps, path_length, reflexes, escapes, reached, start (E, 2), straight_line);
    trajectories: list of (epoch, (M, 2) array of points) for the recorded epochs;
    model: the learned Network; seconds: wall-clock time; out: the run's folder (None if temporary).
    """

    def __init__(self, metrics, trajectories, model, seconds, out):
        self.metrics = metrics
        self.trajectories = trajectories
        self.model = model
        self.seconds = seconds
        self.out = out

    @property
    def epochs(self):
        return len(self.metrics["reached"])

    def dataframe(self):
        """The metrics as a pandas DataFrame (pandas must be installed), one row per epoch."""
        import pandas as pd
        columns = {k: v for k, v in self.metrics.items() if k != "start"}
        columns["start_x"] = self.metrics["start"][:, 0]
        columns["start_y"] = self.metrics["start"][:, 1]
        return pd.DataFrame(columns).rename_axis("epoch")

    def __repr__(self):
        return f"<rbfnav.RunResult: {self.epochs} epochs, {int(self.metrics['reached'].sum())} reached>"
