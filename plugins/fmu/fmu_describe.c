/* Writes the FMU's modelDescription.xml from the variable table, so that
 * the description and the code have one source.
 *
 *   fmu_describe > modelDescription.xml */
#include <stdio.h>
#include <string.h>

#include "fmu_instance.h"

typedef struct {
  const char *name, *base;
} unit_def;

static const unit_def units[] = {
    {"s", "s=\"1\""},           {"m", "m=\"1\""},
    {"m/s", "m=\"1\" s=\"-1\""}, {"rad", "rad=\"1\""},
    {"rad/s", "rad=\"1\" s=\"-1\""}, {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
    {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""}, {"m2", "m=\"2\""},
    {"Pa", "kg=\"1\" m=\"-1\" s=\"-2\""},
};

static void xml_text(const char *s) {
  for (; *s; s++) {
    if (*s == '<') fputs("&lt;", stdout);
    else if (*s == '>') fputs("&gt;", stdout);
    else if (*s == '&') fputs("&amp;", stdout);
    else if (*s == '"') fputs("&quot;", stdout);
    else putchar(*s);
  }
}

static void variable(const fmu_variable *v) {
  static const char *const types[] = {"Float64", "Int32", "String"};
  static const char *const causalities[] = {"parameter", "input", "output", "independent"};
  const char *variability = v->causality == FMU_PARAMETER ? "fixed"
                            : v->type == FMU_FLOAT64        ? "continuous"
                                                            : "discrete";
  printf("    <%s name=\"%s\" valueReference=\"%u\" causality=\"%s\" variability=\"%s\"",
         types[v->type], v->name, v->vr, causalities[v->causality], variability);
  if (v->description) {
    fputs(" description=\"", stdout);
    xml_text(v->description);
    putchar('"');
  }
  if (v->unit) printf(" unit=\"%s\"", v->unit);
  if (v->start && v->type != FMU_STRING) printf(" start=\"%s\"", v->start);
  if (v->type == FMU_STRING) {
    fputs(">\n      <Start value=\"", stdout);
    xml_text(v->start ? v->start : "");
    printf("\"/>\n    </%s>\n", types[v->type]);
  } else {
    puts("/>");
  }
}

int main(void) {
  printf("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"skog_tyre\"\n"
         "  description=\"The Skog five-disc forestry tyre (libskog %s) on a Skog terrain\"\n"
         "  generationTool=\"Skog plugins/fmu/fmu_describe\" version=\"%s\"\n"
         "  instantiationToken=\"%s\" variableNamingConvention=\"flat\">\n",
         skog_version_string(), SKOG_VERSION_STRING, FMU_INSTANTIATION_TOKEN);
  printf("  <CoSimulation modelIdentifier=\"%s\" canHandleVariableCommunicationStepSize=\"true\"\n"
         "    canGetAndSetFMUState=\"false\" canSerializeFMUState=\"false\"\n"
         "    providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\"\n"
         "    hasEventMode=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\"\n"
         "    maxOutputDerivativeOrder=\"0\"/>\n",
         FMU_MODEL_IDENTIFIER);
  puts("  <UnitDefinitions>");
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    printf("    <Unit name=\"%s\"><BaseUnit %s/></Unit>\n", units[i].name, units[i].base);
  puts("  </UnitDefinitions>");
  puts("  <LogCategories>\n"
       "    <Category name=\"logStatusError\" description=\"errors (always logged)\"/>\n"
       "    <Category name=\"logStatusWarning\" description=\"warnings\"/>\n"
       "    <Category name=\"logAll\" description=\"everything else\"/>\n"
       "  </LogCategories>");
  puts("  <DefaultExperiment startTime=\"0\" stopTime=\"1\" stepSize=\"0.001\"/>");
  puts("  <ModelVariables>");
  for (size_t i = 0; i < fmu_variable_count; i++) variable(&fmu_variables[i]);
  puts("  </ModelVariables>");
  /* The outputs come from fmi3DoStep, from the inputs before it: none
   * depends directly on an input. */
  puts("  <ModelStructure>");
  for (size_t i = 0; i < fmu_variable_count; i++)
    if (fmu_variables[i].causality == FMU_OUTPUT)
      printf("    <Output valueReference=\"%u\" dependencies=\"\"/>\n", fmu_variables[i].vr);
  for (size_t i = 0; i < fmu_variable_count; i++)
    if (fmu_variables[i].causality == FMU_OUTPUT)
      printf("    <InitialUnknown valueReference=\"%u\" dependencies=\"\"/>\n",
             fmu_variables[i].vr);
  puts("  </ModelStructure>");
  puts("</fmiModelDescription>");
  return 0;
}
