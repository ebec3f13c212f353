package trifocal_test

import (
	"bytes"
	"encoding/json"
	"errors"
	"fmt"
	"math"
	"os"
	"os/exec"
	"strings"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// bindingOptions is every Option constant of the package with the name the
// library's table must give it (the lower-case TFT_OPT_ suffix).
var bindingOptions = []struct {
	key  trifocal.Option
	name string
}{
	{trifocal.OptEquationsPerPoint, "equations_per_point"},
	{trifocal.OptCameraMethod, "camera_method"},
	{trifocal.OptLineReweight, "line_reweight"},
	{trifocal.OptTriangulationIterations, "triangulation_iterations"},
	{trifocal.OptMaxIterations, "max_iterations"},
	{trifocal.OptFunctionTolerance, "function_tolerance"},
	{trifocal.OptParameterTolerance, "parameter_tolerance"},
	{trifocal.OptGradientTolerance, "gradient_tolerance"},
	{trifocal.OptInitialDamping, "initial_damping"},
	{trifocal.OptLoss, "loss"},
	{trifocal.OptLossScale, "loss_scale"},
	{trifocal.OptRansacMaxSamples, "ransac_max_samples"},
	{trifocal.OptRansacSampler, "ransac_sampler"},
	{trifocal.OptRansacLocalRounds, "ransac_local_rounds"},
	{trifocal.OptEpipoles, "epipoles"},
	{trifocal.OptPointReweight, "point_reweight"},
	{trifocal.OptNoiseSigma, "noise_sigma"},
}

// TestOptionTableAgrees: the library's own table (tft_option_count,
// tft_option_info, tft_option_key) has exactly the options of this package,
// under their names, and the names round-trip.
func TestOptionTableAgrees(t *testing.T) {
	if n := trifocal.OptionCount(); n != len(bindingOptions) {
		t.Fatalf("the library has %d options, the binding %d", n, len(bindingOptions))
	}
	table := trifocal.Options()
	if len(table) != len(bindingOptions) {
		t.Fatalf("Options() has %d entries", len(table))
	}
	for i, o := range bindingOptions {
		info, err := o.key.Info()
		must(t, err)
		if info.Key != o.key || info.Name != o.name || o.key.String() != o.name {
			t.Errorf("%d: key %d is %q (%v), want %q", i, int(o.key), info.Name, o.key, o.name)
		}
		if table[i].Key != o.key || table[i].Name != o.name {
			t.Errorf("Options()[%d] = %v %q", i, table[i].Key, table[i].Name)
		}
		for _, name := range []string{o.name, strings.ReplaceAll(o.name, "_", "-")} {
			if k, err := trifocal.OptionByName(name); err != nil || k != o.key {
				t.Errorf("OptionByName(%q) = %v, %v", name, k, err)
			}
		}
		if info.Help == "" || info.Min > info.Default || info.Default > info.Max {
			t.Errorf("%s: %+v", o.name, info)
		}
	}
	for _, bad := range []string{"", "no_such_option", "Max_Iterations", "loss\x00x"} {
		_, err := trifocal.OptionByName(bad)
		wantErr(t, "OptionByName "+bad, err, trifocal.ErrInvalidArgument)
	}
	_, err := trifocal.Option(len(bindingOptions) + 1).Info()
	wantErr(t, "Info of an unknown key", err, trifocal.ErrInvalidArgument)
	if s := trifocal.Option(0).String(); s != "Option(0)" {
		t.Errorf("Option(0).String() = %q", s)
	}
}

// TestOptionEnumValues: the enum options' value names are those of the
// header's constants, both ways.
func TestOptionEnumValues(t *testing.T) {
	enums := map[trifocal.Option]map[string]int{
		trifocal.OptCameraMethod: {"recompute": trifocal.CamerasRecompute,
			"closed-form": trifocal.CamerasClosedForm, "direct": trifocal.CamerasDirect},
		trifocal.OptLoss: {"none": trifocal.LossNone, "huber": trifocal.LossHuber,
			"cauchy": trifocal.LossCauchy},
		trifocal.OptRansacSampler: {"linear": trifocal.SamplerLinear,
			"six-point": trifocal.SamplerSixPoint, "auto": trifocal.SamplerAuto},
		trifocal.OptEpipoles: {"paper": trifocal.EpipolesPaper, "algebraic": trifocal.EpipolesAlgebraic},
	}
	for _, info := range trifocal.Options() {
		values, isEnum := enums[info.Key]
		if isEnum != (info.Type == trifocal.OptionEnum) {
			t.Errorf("%s: type %v", info.Name, info.Type)
			continue
		}
		if len(info.Values) != len(values) {
			t.Errorf("%s: values %v", info.Name, info.Values)
		}
		for name, v := range values {
			if got, err := info.Key.Value(name); err != nil || got != float64(v) {
				t.Errorf("%s: Value(%q) = %v, %v; want %d", info.Name, name, got, err, v)
			}
			if got := info.Key.ValueName(v); got != name {
				t.Errorf("%s: ValueName(%d) = %q, want %q", info.Name, v, got, name)
			}
		}
	}
	if v, err := trifocal.OptCameraMethod.Value("closed_form"); err != nil || v != trifocal.CamerasClosedForm {
		t.Errorf("'-' and '_' alike: %v %v", v, err)
	}
	_, err := trifocal.OptCameraMethod.Value("sideways")
	e := wantErr(t, "Value sideways", err, trifocal.ErrInvalidArgument)
	if !strings.Contains(e.Message, "camera_method") || !strings.Contains(e.Message, "closed-form") {
		t.Errorf("message %q does not name the option and its values", e.Message)
	}
	_, err = trifocal.OptMaxIterations.Value("many")
	wantErr(t, "Value of a number option", err, trifocal.ErrInvalidArgument)
	if trifocal.OptMaxIterations.ValueName(0) != "" || trifocal.OptLoss.ValueName(9) != "" {
		t.Error("ValueName of no value")
	}
}

// TestOptionDefaultsAndRanges: a new Problem holds the table's defaults,
// and the table's ranges are the ones the library enforces.
func TestOptionDefaultsAndRanges(t *testing.T) {
	p := newProblem(t)
	for _, info := range trifocal.Options() {
		if v, err := p.GetOption(info.Key); err != nil || v != info.Default {
			t.Errorf("%s: %v (%v), default %v", info.Name, v, err, info.Default)
		}
		if v, err := p.GetOptionByName(info.Name); err != nil || v != info.Default {
			t.Errorf("%s by name: %v (%v)", info.Name, v, err)
		}
		if !math.IsInf(info.Max, 1) {
			wantErr(t, info.Name+" above max", p.SetOption(info.Key, info.Max+1), trifocal.ErrInvalidArgument)
		}
		if info.Type != trifocal.OptionReal {
			wantErr(t, info.Name+" fraction", p.SetOption(info.Key, info.Default+0.5), trifocal.ErrInvalidArgument)
		}
		if info.MinOpen {
			wantErr(t, info.Name+" at the open min", p.SetOption(info.Key, info.Min), trifocal.ErrInvalidArgument)
		}
	}
	_, err := p.GetOptionByName("bogus")
	wantErr(t, "GetOptionByName bogus", err, trifocal.ErrInvalidArgument)
}

// TestMinOrMaxOptions: an option flagged TFT_OPTION_MIN_OR_MAX takes its
// Min and its Max and nothing between (OptEquationsPerPoint: 4 or 9).
func TestMinOrMaxOptions(t *testing.T) {
	p := newProblem(t)
	var flagged []string
	for _, info := range trifocal.Options() {
		if !info.MinOrMax {
			continue
		}
		flagged = append(flagged, info.Name)
		if info.Default != info.Min && info.Default != info.Max {
			t.Errorf("%s: default %v is neither %v nor %v", info.Name, info.Default, info.Min, info.Max)
		}
		for _, v := range []float64{info.Min, info.Max} {
			must(t, p.SetOption(info.Key, v))
		}
		for v := info.Min + 1; v < info.Max; v++ {
			wantErr(t, fmt.Sprintf("%s = %v", info.Name, v), p.SetOption(info.Key, v), trifocal.ErrInvalidArgument)
		}
		if v, _ := p.GetOption(info.Key); v != info.Max {
			t.Errorf("%s: %v after the refused values", info.Name, v)
		}
	}
	if len(flagged) != 1 || flagged[0] != "equations_per_point" {
		t.Errorf("min-or-max options: %v", flagged)
	}
	if info, _ := trifocal.OptEquationsPerPoint.Info(); info.Min != 4 || info.Max != 9 {
		t.Errorf("equations_per_point: %v", info)
	}
	if info, _ := trifocal.OptNoiseSigma.Info(); info.MinOrMax || info.Type != trifocal.OptionReal || info.Default != 0 {
		t.Errorf("noise_sigma: %+v", info)
	}
}

// TestOptionsByName: SetOptionByName takes numbers and value names and
// solves bit for bit like SetOption.
func TestOptionsByName(t *testing.T) {
	byKey := demoProblem(t)
	must(t, byKey.SetOption(trifocal.OptCameraMethod, trifocal.CamerasClosedForm))
	must(t, byKey.SetOption(trifocal.OptEquationsPerPoint, 9))
	must(t, byKey.SetOption(trifocal.OptLoss, trifocal.LossCauchy))
	must(t, byKey.SetOption(trifocal.OptMaxIterations, 9))
	must(t, byKey.SetOption(trifocal.OptFunctionTolerance, 1e-9))
	byName := demoProblem(t)
	for _, kv := range [][2]string{
		{"camera-method", "closed-form"}, {"equations_per_point", "9"}, {"loss", "cauchy"},
		{"max_iterations", " 9 "}, {"function_tolerance", "1e-9"},
	} {
		must(t, byName.SetOptionByName(kv[0], kv[1]))
	}
	for _, info := range trifocal.Options() {
		a, _ := byKey.GetOption(info.Key)
		b, _ := byName.GetOption(info.Key)
		if a != b {
			t.Errorf("%s: %v by key, %v by name", info.Name, a, b)
		}
	}
	for _, p := range []*trifocal.Problem{byKey, byName} {
		must(t, p.Solve())
		_, err := p.Refine()
		must(t, err)
	}
	ta, _ := byKey.Tensor()
	tb, _ := byName.Tensor()
	assertBits(t, "tensor by name", tb[:], ta[:])

	for _, c := range []struct{ name, value, want string }{
		{"nope", "1", `unknown option "nope"`},
		{"camera_method", "sideways", "closed-form"},
		{"max_iterations", "many", "takes a number"},
		{"max_iterations", "2.5", "max_iterations"}, // the library's message
		{"loss_scale", "-1", "loss_scale"},
	} {
		e := wantErr(t, c.name+"="+c.value, byName.SetOptionByName(c.name, c.value), trifocal.ErrInvalidArgument)
		if e.Op != "SetOptionByName" || !strings.Contains(e.Message, c.want) {
			t.Errorf("%s=%s: %v (op %q)", c.name, c.value, e, e.Op)
		}
	}
	wantErr(t, "NaN", byName.SetOptionByName("loss_scale", "NaN"), trifocal.ErrNonFinite)
	must(t, byName.Close())
	if err := byName.SetOptionByName("nope", "1"); !errors.Is(err, trifocal.ErrClosed) {
		t.Errorf("closed: %v", err)
	}
}

// TestOptionsAsTheCLIPrintsThem: `tft solve` prints its options under the
// table's names, enum values by name, integers as integers; the table's
// defaults are what it prints for a run without options.
func TestOptionsAsTheCLIPrintsThem(t *testing.T) {
	cli := os.Getenv("TFT_CLI")
	if cli == "" {
		t.Skip("TFT_CLI is not set (path of the tft executable)")
	}
	out, err := exec.Command(cli, "solve", demoScenePath()).Output()
	must(t, err)
	var o struct {
		Options map[string]any `json:"options"`
		// the counts are ints: a count printed as 5.0 or 5e0 does not decode
		Refinement struct {
			Iterations          int     `json:"iterations"`
			SuccessfulSteps     int     `json:"successful_steps"`
			UnsuccessfulSteps   int     `json:"unsuccessful_steps"`
			InitialCost         float64 `json:"initial_cost"`
			FinalCost           float64 `json:"final_cost"`
			Termination         string  `json:"termination"`
			CostEvaluations     int     `json:"cost_evaluations"`
			JacobianEvaluations int     `json:"jacobian_evaluations"`
		} `json:"refinement"`
	}
	dec := json.NewDecoder(bytes.NewReader(out))
	dec.UseNumber() // to tell 4 from 4.0
	must(t, dec.Decode(&o))
	for _, info := range trifocal.Options() {
		v, ok := o.Options[info.Name]
		if !ok {
			t.Errorf("the CLI prints no option %q", info.Name)
			continue
		}
		num, isNum := v.(json.Number)
		switch info.Type {
		case trifocal.OptionEnum:
			if v != info.Key.ValueName(int(info.Default)) {
				t.Errorf("%s: CLI %v, default %q", info.Name, v, info.Key.ValueName(int(info.Default)))
			}
		case trifocal.OptionInt:
			if i, err := num.Int64(); !isNum || err != nil || float64(i) != info.Default {
				t.Errorf("%s: CLI %v, default %v (an integer)", info.Name, v, info.Default)
			}
		default:
			if f, err := num.Float64(); !isNum || err != nil || f != info.Default {
				t.Errorf("%s: CLI %v, default %v", info.Name, v, info.Default)
			}
		}
	}
	p := demoProblem(t)
	info, err := p.Refine()
	must(t, err)
	r := o.Refinement
	if info.Iterations != r.Iterations || info.SuccessfulSteps != r.SuccessfulSteps ||
		info.UnsuccessfulSteps != r.UnsuccessfulSteps || info.CostEvaluations != r.CostEvaluations ||
		info.JacobianEvaluations != r.JacobianEvaluations {
		t.Errorf("refinement counts: Go %+v, CLI %+v", info, r)
	}
	assertBits(t, "refinement costs", []float64{info.InitialCost, info.FinalCost},
		[]float64{r.InitialCost, r.FinalCost})
	if r.Termination != "convergence" || info.Termination != trifocal.TermConvergence {
		t.Errorf("termination: Go %v, CLI %q", info.Termination, r.Termination)
	}
}
