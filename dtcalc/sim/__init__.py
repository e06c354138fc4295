"""The collision engines: each integrator written once as kicks and drifts
(:mod:`~dtcalc.sim.integrators`), one lane driver for both engines (:mod:`~dtcalc.sim.lanes`:
the step budget, lanes dropped as they end, non-finite states, progress), and the lanes of the
head-on (:mod:`~dtcalc.sim.headon`) and the oblique collision (:mod:`~dtcalc.sim.oblique`). The
engines know no paper and no model name: they run a :class:`dtcalc.models.Law`."""
