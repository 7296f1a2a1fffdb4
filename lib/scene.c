/* The physics of a scene: its background shear rate and its units. Interface: scene.h. */
#include <math.h>
#include <string.h>

#include "membrane.h"
#include "scene.h"

double shcap_scene_shear(const struct shcap_scene *scene, double t)
{
	if (scene->flow == SHCAP_FLOW_NONE)
		return 0;
	return scene->omega > 0 ? cos(scene->omega * t) : 1.0;
}

int shcap_scene_has_gravity(const struct shcap_scene *scene)
{
	return scene->gravity[0] != 0 || scene->gravity[1] != 0 || scene->gravity[2] != 0;
}

const char *shcap_scene_units(const struct shcap_scene *scene, const char *units)
{
	static const char *const no_flow[][2] = {
		{ "1/gamma_max", "mu*a/Gs" }, { "a*gamma_max", "Gs/mu" }, { "gamma_max", "Gs/(mu*a)" }
	};
	/* a drop's tension unit is its interfacial tension sigma */
	static const char *const drop[][2] = {
		{ "mu*a/Gs", "mu*a/sigma" }, { "Gs/mu", "sigma/mu" }, { "Gs/(mu*a)", "sigma/(mu*a)" },
		{ "Gs*a^2", "sigma*a^2" }, { "Gs/a", "sigma/a" }, { "Gs", "sigma" }
	};

	for (size_t i = 0; units && scene->flow == SHCAP_FLOW_NONE && i < 3; i++)
		if (!strcmp(units, no_flow[i][0]))
			units = no_flow[i][1];
	for (size_t i = 0; units && scene->law == SHCAP_LAW_TENSION && i < 6; i++)
		if (!strcmp(units, drop[i][0]))
			return drop[i][1];
	return units;
}
