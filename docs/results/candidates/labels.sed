# Short labels for the sweep job ids of docs/results/candidates (README there): sed -f labels.sed
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping1-inertia_scale10000/tangential dashpot, J*=1e4 mu0.8/
s/mu0\.5-force_damping0-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping1-inertia_scale1/tangential dashpot, J*=1 mu0.5/
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping1-inertia_scaleinf/tangential dashpot, J*=inf mu0.8/
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0\.1-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale10000/rolling mu_r 0.1, J*=1e4 mu0.8/
s/mu0\.5-force_damping0-inertia_rulegrain-rolling_friction0\.1-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale1/rolling mu_r 0.1, J*=1 mu0.5/
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0-slide_resettrue-spin_resetfalse-tangential_damping0-inertia_scale10000/slide reset, J*=1e4 mu0.8/
s/mu0\.5-force_damping0-inertia_rulegrain-rolling_friction0-slide_resettrue-spin_resetfalse-tangential_damping0-inertia_scale1/slide reset, J*=1 mu0.5/
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0-slide_resettrue-spin_resetfalse-tangential_damping0-inertia_scaleinf/slide reset, J*=inf mu0.8/
s/mu0\.8-force_damping0-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resettrue-tangential_damping0-inertia_scale10000/spin reset, J*=1e4 mu0.8/
s/mu0\.5-force_damping0-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resettrue-tangential_damping0-inertia_scale1/spin reset, J*=1 mu0.5/
s/mu0\.8-force_damping0\.2-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale10000/force damping 0.2, J*=1e4 mu0.8/
s/mu0\.5-force_damping0\.2-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale1/force damping 0.2, J*=1 mu0.5/
s/mu0\.8-force_damping0\.2-inertia_rulegrain-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scaleinf/force damping 0.2, J*=inf mu0.8/
s/mu0\.8-force_damping0-inertia_rulereference-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale10000/inertia rule reference, J*=1e4 mu0.8/
s/mu0\.5-force_damping0-inertia_rulereference-rolling_friction0-slide_resetfalse-spin_resetfalse-tangential_damping0-inertia_scale1/inertia rule reference, J*=1 mu0.5/
